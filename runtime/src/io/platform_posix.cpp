// SPDX-License-Identifier: MIT
// dactyl/io/platform.h and file_util.h's ReadFile and WriteFileAtomic on
// Linux (and, untested, other POSIX systems).
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/syscall.h>
#endif

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "dactyl/io/file_util.h"
#include "dactyl/io/platform.h"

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

}  // namespace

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

std::string RealPath(const std::string& path) {
  char* real = realpath(path.c_str(), nullptr);
  if (real == nullptr) return "";
  std::string result(real);
  std::free(real);
  return result;
}

PathInfo StatPath(const std::string& path) {
  PathInfo info;
  struct stat st;
  if (stat(path.c_str(), &st) != 0) return info;
  info.exists = true;
  info.is_folder = S_ISDIR(st.st_mode);
  info.is_file = S_ISREG(st.st_mode);
  info.size = static_cast<uint64_t>(st.st_size);
  info.mtime_ns = st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec;
  info.device = static_cast<uint64_t>(st.st_dev);
  info.inode = static_cast<uint64_t>(st.st_ino);
  return info;
}

bool MakeFolder(const std::string& path, unsigned mode) {
  return mkdir(path.c_str(), static_cast<mode_t>(mode)) == 0;
}

bool RemoveFile(const std::string& path) { return unlink(path.c_str()) == 0 || errno == ENOENT; }

std::FILE* OpenFile(const std::string& path, const char* mode) {
  return std::fopen(path.c_str(), mode);
}

int CreateTempFileBeside(const std::string& path, std::string* temp_path) {
  std::string pattern = path + ".tmp.XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) return -1;
  fchmod(fd, 0644);
  *temp_path = name.data();
  return fd;
}

bool RenameReplacing(const std::string& from, const std::string& to) {
  return std::rename(from.c_str(), to.c_str()) == 0;
}

std::string ExecutableDir() {
  char buffer[4096];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return "";
  std::string path(buffer, static_cast<size_t>(n));
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

std::string EnvironmentVariable(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? value : "";
}

std::vector<std::string> ProgramArguments(int argc, char** argv) {
  return std::vector<std::string>(argv, argv + argc);
}

bool StderrIsTerminal() { return isatty(2) != 0; }

// On Linux each thread has a nice value of its own. 10, not 19: against a
// busy core's other work (a build) the thread still gets about a tenth of
// it, not 1.5 %. Elsewhere it keeps the process's priority.
void LowerThreadPriority() {
#if defined(__linux__)
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
#endif
}

}  // namespace dactyl
