// SPDX-License-Identifier: MIT
// Where Dactyl meets the operating system: the file system beyond reading
// and writing whole files (dactyl/io/file_util.h), the program's own folder,
// its environment and command line, the console. Every path is UTF-8; on
// Windows it reaches the file system through the wide-character API, so
// names in any script work, and '\' separates folders as well as '/'.
// One implementation a system: src/io/platform_posix.cpp (Linux, and other
// POSIX systems untested) and src/io/platform_windows.cpp; nothing else in
// Dactyl calls the system's file or process functions directly.
#ifndef DACTYL_IO_PLATFORM_H_
#define DACTYL_IO_PLATFORM_H_

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace dactyl {

// What separates a path's folders: "/", and on Windows "\\" too.
#ifdef _WIN32
inline constexpr const char* kPathSeparators = "/\\";
#else
inline constexpr const char* kPathSeparators = "/";
#endif
inline bool IsPathSeparator(char c) {
  for (const char* s = kPathSeparators; *s != '\0'; ++s) {
    if (c == *s) return true;
  }
  return false;
}

// What a path names, links followed.
struct PathInfo {
  bool exists = false;
  bool is_folder = false;
  bool is_file = false;  // A regular file.
  uint64_t size = 0;     // In bytes.
  int64_t mtime_ns = 0;  // Last change, nanoseconds since the epoch.
  // The file's identity, the same for every name (link, other spelling)
  // of one file: device and inode, or volume serial and file index.
  uint64_t device = 0;
  uint64_t inode = 0;
};
PathInfo StatPath(const std::string& path);

// Creates one folder (`mode` where permissions exist); false, with errno
// set, when it cannot.
bool MakeFolder(const std::string& path, unsigned mode = 0755);

// The absolute path with links and "." and ".." resolved, or "" when the
// path does not exist.
std::string RealPath(const std::string& path);

// Removes a file; true when it is gone (also when there was none).
bool RemoveFile(const std::string& path);

// Opens a file as std::fopen does (mode "rb", "wb"...); nullptr with errno
// set when it cannot.
std::FILE* OpenFile(const std::string& path, const char* mode);

// Creates a new, empty file beside `path` ("PATH.tmp.XXXXXX", read-write
// for its owner and readable by others) and returns its C runtime file
// descriptor, or -1 with errno set. Its name goes to `*temp_path`.
int CreateTempFileBeside(const std::string& path, std::string* temp_path);

// Replaces `to` with `from` in one step (rename; MoveFileExW on Windows);
// false with errno set when it cannot.
bool RenameReplacing(const std::string& from, const std::string& to);

// The folder of the running program's own file (links resolved), or "".
std::string ExecutableDir();

// An environment variable's value, or "" when it is unset.
std::string EnvironmentVariable(const char* name);

// The command line as UTF-8, argv[0] first. On Windows it is read again
// with the wide-character API (argv holds the ANSI code page's bytes), and
// standard output and error are set to UTF-8 bytes with "\n" line ends, as
// on Linux.
std::vector<std::string> ProgramArguments(int argc, char** argv);

// True when standard error is a terminal (progress lines go there).
bool StderrIsTerminal();

// Lowers the calling thread's priority a little, for background work.
void LowerThreadPriority();

}  // namespace dactyl

#endif  // DACTYL_IO_PLATFORM_H_
