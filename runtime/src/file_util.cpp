// SPDX-License-Identifier: MIT
#include "dactyl/file_util.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace dactyl {

bool ReadFile(const std::string& path, std::string* out, Problems* problems,
              size_t max_bytes) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    problems->AddError(path, 0,
                       std::string("cannot open: ") + std::strerror(errno));
    return false;
  }
  struct stat st;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    problems->AddError(path, 0, "not a regular file");
    close(fd);
    return false;
  }
  if (static_cast<size_t>(st.st_size) > max_bytes) {
    problems->AddError(path, 0,
                       "file too large (" + std::to_string(st.st_size) +
                           " bytes; the limit is " +
                           std::to_string(max_bytes) + ")");
    close(fd);
    return false;
  }
  out->clear();
  out->reserve(static_cast<size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      problems->AddError(path, 0,
                         std::string("cannot read: ") + std::strerror(errno));
      close(fd);
      return false;
    }
    if (n == 0) break;
    out->append(buffer, static_cast<size_t>(n));
    if (out->size() > max_bytes) {
      problems->AddError(path, 0, "file too large");
      close(fd);
      return false;
    }
  }
  close(fd);
  return true;
}

Problems WriteFileAtomic(const std::string& path, const std::string& content) {
  Problems problems;
  std::string pattern = path + ".tmp.XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) {
    problems.AddError(path, 0,
                      std::string("cannot write: ") + std::strerror(errno));
    return problems;
  }
  const std::string temp(name.data());
  auto fail = [&](const char* what) {
    problems.AddError(path, 0, std::string(what) + ": " + std::strerror(errno));
    close(fd);
    unlink(temp.c_str());
    return problems;
  };
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return fail("cannot write");
    done += static_cast<size_t>(n);
  }
  if (fchmod(fd, 0644) != 0) return fail("cannot set permissions");
  if (fsync(fd) != 0) return fail("cannot flush to disk");
  if (close(fd) != 0) {
    problems.AddError(path, 0,
                      std::string("cannot close: ") + std::strerror(errno));
    unlink(temp.c_str());
    return problems;
  }
  if (rename(temp.c_str(), path.c_str()) != 0) {
    problems.AddError(path, 0,
                      std::string("cannot replace: ") + std::strerror(errno));
    unlink(temp.c_str());
    return problems;
  }
  // Make the rename itself durable.
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  const int dir_fd = open(dir.empty() ? "/" : dir.c_str(), O_RDONLY | O_CLOEXEC);
  if (dir_fd >= 0) {
    fsync(dir_fd);
    close(dir_fd);
  }
  return problems;
}

Problems WriteFileIfChanged(const std::string& path, const std::string& content,
                            bool* written) {
  if (written != nullptr) *written = false;
  std::string existing;
  Problems ignored;
  if (ReadFile(path, &existing, &ignored) && existing == content) return {};
  Problems problems = WriteFileAtomic(path, content);
  if (written != nullptr) *written = !problems.HasErrors();
  return problems;
}

std::string JoinPath(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  if (dir.back() == '/') return dir + name;
  return dir + "/" + name;
}

int LineOfOffset(const std::string& text, size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

}  // namespace dactyl
