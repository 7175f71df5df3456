#include "imaging/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>

namespace candela {
namespace {

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// A new file with a random name next to final_path, created exclusively so
// that no other writer can share it; permissions as for any new file (umask).
std::filesystem::path create_temporary(const std::filesystem::path& final_path) {
  std::random_device device;
  std::mt19937_64 bits((static_cast<std::uint64_t>(device()) << 32) ^ device());
  const std::filesystem::path dir = final_path.parent_path();
  int last_error = 0;
  for (int attempt = 0; attempt < 16; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, ".tmp-%016llx", static_cast<unsigned long long>(bits()));
    const std::filesystem::path temp = dir / ("." + final_path.filename().string() + suffix);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return temp;
    }
    last_error = errno;
    if (last_error != EEXIST) break;
  }
  throw std::system_error(last_error, std::generic_category(),
                          "cannot create a temporary file in " + quoted(dir.empty() ? "." : dir));
}

void sync_file(const std::filesystem::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::system_error(errno, std::generic_category(), "cannot reopen " + quoted(p));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw std::system_error(err, std::generic_category(), "cannot sync " + quoted(p));
}

}  // namespace

void write_file_atomically(const std::filesystem::path& final_path, const char* what,
                           const std::function<void(const std::filesystem::path& temporary)>& write) {
  const std::string failure = std::string("cannot write ") + what + " " + quoted(final_path) + ": ";
  if (final_path.empty() || !final_path.has_filename())
    throw std::runtime_error(failure + "not a file name");
  std::filesystem::path temp;
  try {
    temp = create_temporary(final_path);
    write(temp);
    sync_file(temp);
    std::filesystem::rename(temp, final_path);
  } catch (const std::exception& e) {
    if (!temp.empty()) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
    }
    throw std::runtime_error(failure + e.what());
  } catch (...) {
    if (!temp.empty()) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
    }
    throw std::runtime_error(failure + "unknown error");
  }
}

}  // namespace candela
