// The firmware builds without exceptions (firmware rules), so Boost calls these where it would
// throw. Every Asio call the agent makes takes an error_code; reaching one is a bug, and the
// agent stops with the reason rather than run on in a state nobody checked.
#include <boost/throw_exception.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>

namespace boost {

void throw_exception(const std::exception& e) {
  std::fprintf(stderr, "couplet-agent: fatal: %s\n", e.what());
  std::abort();
}

void throw_exception(const std::exception& e, const boost::source_location& where) {
  std::fprintf(stderr, "couplet-agent: fatal: %s (%s:%u)\n", e.what(), where.file_name(),
               static_cast<unsigned>(where.line()));
  std::abort();
}

}  // namespace boost
