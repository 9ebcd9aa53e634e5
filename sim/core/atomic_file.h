#pragma once
// Atomic file output: everything is written to a temporary file beside the target, then renamed
// over it, so an interrupted run never leaves a half-written file under the final name.

#include <functional>
#include <string>

namespace millimap {

// Writes `bytes` to `path` atomically. Throws IoError naming the path on failure.
void WriteFileAtomic(const std::string& path, const std::string& bytes);

// For writers that take a path: `write` receives a temporary path with the same extension, in
// the same directory, and returns false on failure (IoError naming `path`, with errno's reason);
// the file is then renamed to `path`. Creates missing parent directories.
void WriteViaTemporary(const std::string& path,
                       const std::function<bool(const std::string&)>& write);

// Removes the temporaries that writers killed mid-file left in `dir` (not its subfolders):
// hidden files named as WriteViaTemporary names them, of a process no longer alive (gone, or
// a zombie not yet reaped). Returns how many. For resuming a job.
size_t RemoveStaleTemporaries(const std::string& dir);

// Creates a directory and its parents; throws IoError naming it on failure.
void CreateDirectories(const std::string& dir);

}  // namespace millimap
