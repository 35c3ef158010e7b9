// A run directory's files (docs/runtime.md, "The run directory"): an earlier run's files set
// aside before a new run writes there, files replaced whole (a temporary file, then a rename),
// and the digest that ties a trace to the scenario it was recorded from.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace couplet::run {

// What `couplet run` writes into a run directory.
[[nodiscard]] const std::vector<std::string>& run_entries();

// Moves those of `entries` that exist in `rundir` into a fresh `rundir/previous-N/` (N one more
// than the largest there) and returns its path, or "" when there was nothing to move. Throws
// UserError when they cannot be moved.
std::string set_aside_previous(const std::string& rundir, const std::vector<std::string>& entries);

// Writes all of `text` to the open file `fd` (again after a partial write or EINTR); false with
// errno set when it cannot.
[[nodiscard]] bool write_all(int fd, const std::string& text);

// Writes `text` to `path` through `path.tmp` and a rename: a reader sees the old file or the
// whole new one, never a part. Throws UserError when it cannot.
void write_file_atomically(const std::string& path, const std::string& text);

// JSON text of `j` (indented by `indent`, none when negative) that never throws: a string that is
// not UTF-8 (a path) has its bad bytes replaced by U+FFFD.
[[nodiscard]] std::string json_text(const nlohmann::json& j, int indent = 2);
[[nodiscard]] std::string json_text(const nlohmann::ordered_json& j, int indent = 2);

// "sha256:" and the lowercase hex SHA-256 of the file's bytes. Throws UserError when it cannot be
// read.
[[nodiscard]] std::string file_digest(const std::string& path);

}  // namespace couplet::run
