#pragma once
// Atomic saving: content goes to a temporary file in the target's folder, which is then renamed
// over the target, so a reader never sees a half-written file and a failure loses nothing.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace ms {

// Calls write(stream) on a temporary file, flushes it and renames it to `path`.
// Throws FileError (and removes the temporary) when anything fails.
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write,
                         bool binary = false);

void writeTextFileAtomically(const std::filesystem::path& path, const std::string& text);

// Reads a whole file; throws FileError when it cannot be opened or read.
std::string readWholeFile(const std::filesystem::path& path);

}  // namespace ms
