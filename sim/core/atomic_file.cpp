#include "sim/core/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "sim/core/error.h"

namespace millimap {
namespace fs = std::filesystem;

namespace {
std::string TemporaryPathFor(const fs::path& target) {
  // Hidden, per-process name with the target's extension, so format-by-extension writers work.
  const std::string name = "." + target.stem().string() + ".tmp" + std::to_string(getpid()) +
                           target.extension().string();
  return (target.parent_path() / name).string();
}
// Whether process `pid` is alive: it exists and is no zombie. A killed process stays a zombie
// until its parent or init reaps it (timeout(1) returns before that), and its temporaries are
// stale all the same.
bool ProcessAlive(long pid) {
  if (kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return !fs::exists("/proc/self/stat");  // gone, or no /proc
  // "pid (name) S ...": the name may hold spaces and parentheses, the state follows the last ')'.
  const size_t close = line.rfind(')');
  if (close == std::string::npos || close + 2 >= line.size()) return true;
  const char state = line[close + 2];
  return state != 'Z' && state != 'X';
}

}  // namespace

size_t RemoveStaleTemporaries(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  size_t removed = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    // ".<stem>.tmp<pid><ext>", as TemporaryPathFor names them; those of live processes (other
    // shards of a job) stay.
    const std::string name = entry.path().filename().string();
    const size_t tmp = name.rfind(".tmp");
    if (name.empty() || name[0] != '.' || tmp == std::string::npos) continue;
    const long pid = std::strtol(name.c_str() + tmp + 4, nullptr, 10);
    if (pid <= 0) continue;
    if (!ProcessAlive(pid)) {
      removed += fs::remove(entry.path(), ec) ? 1 : 0;
    }
  }
  return removed;
}

void CreateDirectories(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) ThrowIoError(dir, "cannot create directory: " + ec.message());
}

void WriteViaTemporary(const std::string& path,
                       const std::function<bool(const std::string&)>& write) {
  const fs::path target(path);
  CreateDirectories(target.parent_path().string());
  const std::string tmp = TemporaryPathFor(target);
  bool ok = false;
  errno = 0;
  try {
    ok = write(tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (!ok) {
    const int reason = errno;
    std::remove(tmp.c_str());
    ThrowIoError(path, reason != 0 ? "cannot write file: " + std::string(std::strerror(reason))
                                   : std::string("cannot write file"));
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::remove(tmp.c_str());
    ThrowIoError(path, "cannot rename temporary file into place: " + ec.message());
  }
}

void WriteFileAtomic(const std::string& path, const std::string& bytes) {
  WriteViaTemporary(path, [&bytes](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    return static_cast<bool>(out);
  });
}

}  // namespace millimap
