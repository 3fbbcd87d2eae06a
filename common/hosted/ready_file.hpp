#pragma once
// A program started in the background tells its script that it is listening by creating an
// empty file. The script polls for that file instead of sleeping for a guessed start-up time,
// which a loaded guest (QEMU/TCG, UML) can exceed: a guess too short loses the first frames or
// changes how many handshake attempts a run needs, so runs stop being repeatable.
#include <string>

namespace fopid::hosted {

// Creates (or truncates) `path`; false and a message naming the path when it cannot.
bool create_ready_file(const std::string& path, std::string& error);

}  // namespace fopid::hosted
