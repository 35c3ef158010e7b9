#include "host/ltl/patterns.h"

namespace couplet::ltl {

const FormulaFamily& hkrss_patterns() {
  static const FormulaFamily family{
      "hkrss",
      {
          "G(Fp0 & F!p0)",
          "GFp0 & GF!p0",
          "GF(!(p1 <-> Xp1) | !(p0 <-> Xp0))",
          "GF(!(p1 <-> Xp1) | !(p0 <-> Xp0) | !(p2 <-> Xp2) | !(p3 <-> Xp3))",
          "G!p0",
          "G((p0 -> F!p0) & (!p0 -> Fp0))",
          "G(p0 -> F(p0 & p1))",
          "G(p0 -> F((!p0 & p1 & p2 & p3) -> Fp4))",
          "G(p0 -> F!p1)",
          "G(p0 -> Fp1)",
          "G(p0 -> F(p1 -> Fp2))",
          "G(p0 -> F((p1 & p2) -> Fp3))",
          "G((p0 -> Fp1) & (p2 -> Fp3) & (p4 -> Fp5) & (p6 -> Fp7))",
          "G(!p0 & !p1)",
          "G!(p0 & p1)",
          "G(p0 -> p1)",
          "G((p0 -> !p1) & (p1 -> !p0))",
          "G(!p0 -> (p1 <-> !p2))",
          "G((!p0 & (p1 | p2 | p3)) -> p4)",
          "G((p0 & p1) -> (p2 | !(p3 & p4)))",
          "G((!p0 & p1 & !p2 & !p3 & !p4) -> F(!p5 & !p6 & !p7 & !p8))",
          "G((p0 & p1 & !p2 & !p3 & !p4) -> F(p5 & !p6 & !p7 & !p8))",
          "G(!p0 -> !(p1 & p2 & p3 & p4 & p5))",
          "G(!p0 -> ((p1 & p2 & p3 & p4) -> !p5))",
          "G((p0 & p1) -> (p2 | p3 | !(p4 & p5)))",
          "G((!p0 & (p1 | p2 | p3 | p4)) -> (!p5 <-> p6))",
          "G((p0 & p1) -> (p2 | p3 | p4 | !(p5 & p6)))",
          "G((p0 & p1) -> (p2 | p3 | p4 | p5 | !(p6 & p7)))",
          "G((p0 & p1 & !p2 & Xp2) -> X(p3 | X(!p1 | p3)))",
          "G((p0 & p1 & !p2 & Xp2) -> X(X!p1 | (p2 U (!p2 U (p2 U (!p1 | p3))))))",
          "G(p0 & p1 & !p2 & Xp2) -> X(X!p1 | (p2 U (!p2 U (p2 U (!p1 | p3)))))",
          "G(p0 -> (p1 U (!p1 U (!p2 | p3))))",
          "G(p0 -> (p1 U (!p1 U (p2 | p3))))",
          "G((!p0 & p1) -> Xp2)",
          "G(p0 -> X(p0 | p1))",
          "G((!(p1 <-> Xp1) | !(p0 <-> Xp0) | !(p2 <-> Xp2) | !(p3 <-> Xp3)) -> (X!p4 & "
          "X(!(!(p1 <-> Xp1) | !(p0 <-> Xp0) | !(p2 <-> Xp2) | !(p3 <-> Xp3)) U p4)))",
          "G((p0 & !p1 & Xp1 & Xp0) -> (p2 -> Xp3))",
          "G(p0 -> X(!p0 U p1))",
          "G((!p0 & Xp0) -> X((p0 U p1) | Gp0))",
          "G((!p0 & Xp0) -> X(p0 U (p0 & !p1 & X(p0 & p1))))",
          "G((!p0 & Xp0) -> X(p0 U (p0 & !p1 & X(p0 & p1 & (p0 U (p0 & !p1 & X(p0 & p1)))))))",
          "G((p0 & X!p0) -> X(!p0 U (!p0 & !p1 & X(!p0 & p1 & (!p0 U (!p0 & !p1 & X(!p0 & "
          "p1)))))))",
          "G((p0 & X!p0) -> X(!p0 U (!p0 & !p1 & X(!p0 & p1 & (!p0 U (!p0 & !p1 & X(!p0 & p1 & "
          "(!p0 U (!p0 & !p1 & X(!p0 & p1))))))))))",
          "G((!p0 & Xp0) -> X(!(!p0 & Xp0) U (!p1 & Xp1)))",
          "G(!p0 | X(!p0 | X(!p0 | X(!p0 | X(!p0 | X(!p0 | X(!p0 | X(!p0 | X(!p0 | X(!p0 | "
          "X(!p0 | X!p0)))))))))))",
          "G((Xp0 -> p0) -> (p1 <-> Xp1))",
          "G((Xp0 -> p0) -> ((p1 -> Xp1) & (!p1 -> X!p1)))",
          "!p0 U G!((p1 & p2) | (p3 & p4) | (p2 & p3) | (p2 & p4) | (p1 & p4) | (p1 & p3))",
          "!p0 U p1",
          "(p0 U p1) | Gp0",
          "p0 & XG!p0",
          "XG(p0 -> (G!p1 | (!Xp1 U p2)))",
          "XG((p0 & !p1) -> (G!p1 | (!p1 U p2)))",
          "XG((p0 & p1) -> ((p1 U p2) | Gp1))",
          "Xp0 & G((!p0 & Xp0) -> XXp0)",
      }};
  return family;
}

const FormulaFamily& pelanek_patterns() {
  static const FormulaFamily family{"p",
                                    {
                                        "G(p0 -> Fp1)",
                                        "(GFp1 & GFp0) -> GFp2",
                                        "G(p0 -> (p1 & (p2 U p3)))",
                                        "F(p0 | p1)",
                                        "GF(p0 | p1)",
                                        "(p0 U p1) -> ((p2 U p3) | Gp2)",
                                        "G(p0 -> (!p1 U (p1 U (!p1 & (p2 R !p1)))))",
                                        "G(p0 -> (p1 R !p2))",
                                        "G(!p0 -> Fp0)",
                                        "G(p0 -> F(p1 | p2))",
                                        "!(!(p0 | p1) U p2) & G(p3 -> !(!(p0 | p1) U p2))",
                                        "G!p0 -> G!p1",
                                        "G(p0 -> (G!p1 | (!p2 U p1)))",
                                        "G(p0 -> (p1 R (p1 | !p2)))",
                                        "G((p0 & p1) -> (!p1 R (p0 | !p1)))",
                                        "G(p0 -> F(p1 & p2))",
                                        "G(p0 -> (!p1 U (p1 U (p1 & p2))))",
                                        "G(p0 -> (!p1 U (p1 U (!p1 U (p1 U (p1 & p2))))))",
                                        "GFp0 -> GFp1",
                                        "GF(p0 | p1) & GF(p1 | p2)",
                                    }};
  return family;
}

std::string nested_x(int depth) {
  std::string s = "G(!p0";
  for (int i = 0; i < depth; ++i) s += " | X(!p0";
  s.append(static_cast<std::size_t>(depth), ')');
  return s + ")";
}

FormulaFamily nested_x_family(int max_depth) {
  FormulaFamily f{"xchain", {}};
  for (int d = 1; d <= max_depth; ++d) f.formulas.push_back(nested_x(d));
  return f;
}

}  // namespace couplet::ltl
