// A verification report as verify.json and as the text `couplet verify` prints.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "host/verify/report.h"

namespace couplet::verify {

[[nodiscard]] nlohmann::json to_json(const Report& report);
// to_json read back (verify.json); the protocol / failure counts are recounted from the
// violations. Throws nlohmann::json::exception on a field of the wrong type or a violation of no
// known kind.
[[nodiscard]] Report from_json(const nlohmann::json& j);
[[nodiscard]] std::string to_text(const Report& report);

}  // namespace couplet::verify
