#pragma once
// Reading an input file whole, the one way every hosted reader does it. A path that is not a
// regular file (a directory, /dev/zero, a FIFO that never ends) or a file larger than the
// reader's limit is refused before anything is read, so no reader hangs, aborts or exhausts
// memory on a wrong path; a read error is an error, never a silently shorter file. JSON numbers
// beyond double (1e999) and malformed text are InputErrors naming the file.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace fopid::hosted {

// Coefficient, plant and scenario files are a few kB; 16 MiB leaves room for any honest one.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{16} << 20;

// The file's bytes; otherwise throws InputError(field, "cannot read WHAT 'PATH': why"), where
// `what` names the kind of file for the user ("plant file", "scenario").
std::string read_input_file(const std::string& path, const std::string& field, const std::string& what = "input file",
                            std::size_t max_bytes = kMaxInputFileBytes);

// Parses `text` read from `path`; throws InputError(field, "PATH: not valid JSON: ...").
nlohmann::json parse_json_input(const std::string& text, const std::string& path, const std::string& field);

}  // namespace fopid::hosted
