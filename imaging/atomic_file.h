#pragma once
// Writing a file so that it appears complete or not at all: the content goes
// to a temporary file in the same directory, which is renamed over the final
// name only once it has been written and flushed to disk.

#include <filesystem>
#include <functional>

namespace candela {

// Creates a new, empty temporary file next to final_path (named
// ".<final name>.tmp-<random>"), calls write(temporary path) to fill it,
// syncs it and renames it to final_path, replacing any existing file.
// If anything fails -- creating the temporary, write throwing, syncing,
// renaming -- the temporary is removed, final_path is left as it was, and a
// std::runtime_error naming final_path (with the cause) is thrown.
// `what` names the kind of file in the message, e.g. "EXR image".
void write_file_atomically(const std::filesystem::path& final_path, const char* what,
                           const std::function<void(const std::filesystem::path& temporary)>& write);

}  // namespace candela
