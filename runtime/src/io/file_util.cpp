// SPDX-License-Identifier: MIT
#include "dactyl/io/file_util.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace dactyl {

bool ReadFile(const std::string& path, std::string* out, Problems* problems, size_t max_bytes,
              bool* missing) {
  if (missing != nullptr) *missing = false;
  // O_NONBLOCK: opening a FIFO without a writer would wait forever.
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    if (missing != nullptr && errno == ENOENT) {
      *missing = true;
      return false;
    }
    problems->AddError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    return false;
  }
  struct stat st;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    problems->AddError(path, 0,
                       S_ISDIR(st.st_mode) ? "is a folder, not a file" : "not a regular file");
    close(fd);
    return false;
  }
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  if (static_cast<size_t>(st.st_size) > max_bytes) {
    problems->AddError(path, 0,
                       "file too large (" + std::to_string(st.st_size) + " bytes; the limit is " +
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
      problems->AddError(path, 0, std::string("cannot read: ") + std::strerror(errno));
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

namespace {

std::string DirOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string RealPath(const std::string& path) {
  char* real = realpath(path.c_str(), nullptr);
  if (real == nullptr) return "";
  std::string result(real);
  std::free(real);
  return result;
}

}  // namespace

FileStamp StampOf(std::string_view content) {
  FileStamp stamp;
  stamp.exists = true;
  stamp.size = content.size();
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : content) {
    h ^= c;
    h *= 1099511628211ull;
  }
  stamp.hash = h;
  return stamp;
}

FileStamp StampFile(const std::string& path, size_t max_bytes) {
  std::string content;
  Problems problems;
  bool missing = false;
  if (ReadFile(path, &content, &problems, max_bytes, &missing)) return StampOf(content);
  FileStamp stamp;
  if (!missing) {
    stamp.exists = true;
    stamp.size = UINT64_MAX;  // Unreadable: equal to no content's stamp.
  }
  return stamp;
}

Problems WriteFileAtomic(const std::string& requested, const std::string& content) {
  Problems problems;
  std::string path = requested;
  mode_t mode = 0644;
  bool existed = false;
  uid_t uid = 0;
  gid_t gid = 0;
  struct stat st;
  if (lstat(requested.c_str(), &st) == 0) {
    if (S_ISLNK(st.st_mode)) {
      const std::string target = RealPath(requested);
      const std::string folder = RealPath(DirOf(requested));
      if (target.empty()) {
        problems.AddError(requested, 0, "not written: a link to a file that does not exist");
        return problems;
      }
      if (folder.empty() || target.compare(0, folder.size() + 1, folder + "/") != 0) {
        problems.AddError(requested, 0,
                          "not written: a link to a file outside its folder (" + target + ")");
        return problems;
      }
      path = target;
      if (stat(path.c_str(), &st) != 0) {
        problems.AddError(requested, 0, std::string("cannot write: ") + std::strerror(errno));
        return problems;
      }
    }
    if (!S_ISREG(st.st_mode)) {
      problems.AddError(requested, 0, "not written: not a regular file");
      return problems;
    }
    if ((st.st_mode & 0222) == 0 || access(path.c_str(), W_OK) != 0) {
      problems.AddError(requested, 0, "not written: the file is read-only");
      return problems;
    }
    existed = true;
    mode = st.st_mode & 07777;
    uid = st.st_uid;
    gid = st.st_gid;
  }
  std::string pattern = path + ".tmp.XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) {
    problems.AddError(requested, 0, std::string("cannot write: ") + std::strerror(errno));
    return problems;
  }
  const std::string temp(name.data());
  auto fail = [&](const char* what) {
    problems.AddError(requested, 0, std::string(what) + ": " + std::strerror(errno));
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
  if (fchmod(fd, mode) != 0) return fail("cannot set permissions");
  // Only a privileged process may give the file back to another owner;
  // anyone else keeps its own (the mode is kept either way).
  if (existed && (uid != geteuid() || gid != getegid())) {
    if (fchown(fd, uid, gid) != 0 && errno != EPERM) return fail("cannot keep the owner");
  }
  if (fsync(fd) != 0) return fail("cannot flush to disk");
  if (close(fd) != 0) {
    problems.AddError(requested, 0, std::string("cannot close: ") + std::strerror(errno));
    unlink(temp.c_str());
    return problems;
  }
  if (rename(temp.c_str(), path.c_str()) != 0) {
    problems.AddError(requested, 0, std::string("cannot replace: ") + std::strerror(errno));
    unlink(temp.c_str());
    return problems;
  }
  // Make the rename itself durable.
  const int dir_fd = open(DirOf(path).c_str(), O_RDONLY | O_CLOEXEC);
  if (dir_fd >= 0) {
    fsync(dir_fd);
    close(dir_fd);
  }
  return problems;
}

Problems WriteFileIfChanged(const std::string& path, const std::string& content, bool* written) {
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
