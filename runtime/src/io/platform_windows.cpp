// SPDX-License-Identifier: MIT
// dactyl/io/platform.h and file_util.h's ReadFile and WriteFileAtomic on
// Windows: UTF-8 paths become UTF-16 for the wide-character API, so any
// name works whatever the ANSI code page; errors read as on Linux where
// the two systems share a meaning ("No such file or directory").
#include <fcntl.h>
#include <io.h>
#include <sys/stat.h>
#include <windows.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "dactyl/io/file_util.h"
#include "dactyl/io/platform.h"

namespace dactyl {
namespace {

std::wstring Wide(const std::string& text) {
  if (text.empty()) return L"";
  const int n =
      MultiByteToWideChar(CP_UTF8, 0, text.data(), static_cast<int>(text.size()), nullptr, 0);
  std::wstring wide(static_cast<size_t>(n), L'\0');
  MultiByteToWideChar(CP_UTF8, 0, text.data(), static_cast<int>(text.size()), wide.data(), n);
  return wide;
}

std::string Utf8(const wchar_t* wide) {
  const int n = WideCharToMultiByte(CP_UTF8, 0, wide, -1, nullptr, 0, nullptr, nullptr);
  if (n <= 1) return "";
  std::string text(static_cast<size_t>(n - 1), '\0');
  WideCharToMultiByte(CP_UTF8, 0, wide, -1, text.data(), n, nullptr, nullptr);
  return text;
}

// The last Win32 error as errno, and as the words strerror gives for it.
int ErrnoOf(DWORD error) {
  switch (error) {
    case ERROR_FILE_NOT_FOUND:
    case ERROR_PATH_NOT_FOUND:
    case ERROR_INVALID_NAME:
      return ENOENT;
    case ERROR_ACCESS_DENIED:
    case ERROR_SHARING_VIOLATION:
    case ERROR_LOCK_VIOLATION:
      return EACCES;
    case ERROR_FILE_EXISTS:
    case ERROR_ALREADY_EXISTS:
      return EEXIST;
    case ERROR_DISK_FULL:
    case ERROR_HANDLE_DISK_FULL:
      return ENOSPC;
    case ERROR_NOT_ENOUGH_MEMORY:
    case ERROR_OUTOFMEMORY:
      return ENOMEM;
    default:
      return EIO;
  }
}

std::string LastError() {
  errno = ErrnoOf(GetLastError());
  return std::strerror(errno);
}

int64_t NanosecondsSinceEpoch(FILETIME t) {
  // FILETIME counts 100 ns steps since 1601.
  const int64_t ticks =
      (static_cast<int64_t>(t.dwHighDateTime) << 32) | static_cast<int64_t>(t.dwLowDateTime);
  return (ticks - 116444736000000000LL) * 100;
}

// Win32 handles closed when they go.
struct Handle {
  HANDLE h = INVALID_HANDLE_VALUE;
  explicit Handle(HANDLE handle) : h(handle) {}
  ~Handle() {
    if (h != INVALID_HANDLE_VALUE) CloseHandle(h);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
};

}  // namespace

bool ReadFile(const std::string& path, std::string* out, Problems* problems, size_t max_bytes,
              bool* missing) {
  if (missing != nullptr) *missing = false;
  const std::wstring wide = Wide(path);
  const DWORD attributes = GetFileAttributesW(wide.c_str());
  if (attributes == INVALID_FILE_ATTRIBUTES) {
    const std::string error = LastError();
    if (missing != nullptr && errno == ENOENT) {
      *missing = true;
      return false;
    }
    problems->AddError(path, 0, "cannot open: " + error);
    return false;
  }
  if (attributes & FILE_ATTRIBUTE_DIRECTORY) {
    problems->AddError(path, 0, "is a folder, not a file");
    return false;
  }
  Handle file(CreateFileW(wide.c_str(), GENERIC_READ,
                          FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE, nullptr,
                          OPEN_EXISTING, FILE_ATTRIBUTE_NORMAL, nullptr));
  if (file.h == INVALID_HANDLE_VALUE) {
    problems->AddError(path, 0, "cannot open: " + LastError());
    return false;
  }
  LARGE_INTEGER size;
  if (GetFileType(file.h) != FILE_TYPE_DISK || !GetFileSizeEx(file.h, &size)) {
    problems->AddError(path, 0, "not a regular file");
    return false;
  }
  if (static_cast<uint64_t>(size.QuadPart) > max_bytes) {
    problems->AddError(path, 0,
                       "file too large (" + std::to_string(size.QuadPart) +
                           " bytes; the limit is " + std::to_string(max_bytes) + ")");
    return false;
  }
  out->clear();
  out->reserve(static_cast<size_t>(size.QuadPart));
  char buffer[1 << 16];
  for (;;) {
    DWORD n = 0;
    if (!::ReadFile(file.h, buffer, sizeof buffer, &n, nullptr)) {
      problems->AddError(path, 0, "cannot read: " + LastError());
      return false;
    }
    if (n == 0) break;
    out->append(buffer, n);
    if (out->size() > max_bytes) {
      problems->AddError(path, 0, "file too large");
      return false;
    }
  }
  return true;
}

Problems WriteFileAtomic(const std::string& path, const std::string& content) {
  Problems problems;
  const DWORD attributes = GetFileAttributesW(Wide(path).c_str());
  if (attributes != INVALID_FILE_ATTRIBUTES) {
    if (attributes & FILE_ATTRIBUTE_DIRECTORY) {
      problems.AddError(path, 0, "not written: not a regular file");
      return problems;
    }
    if (attributes & FILE_ATTRIBUTE_READONLY) {
      problems.AddError(path, 0, "not written: the file is read-only");
      return problems;
    }
  }
  std::string temp;
  const int fd = CreateTempFileBeside(path, &temp);
  if (fd < 0) {
    problems.AddError(path, 0, std::string("cannot write: ") + std::strerror(errno));
    return problems;
  }
  auto fail = [&](const char* what) {
    problems.AddError(path, 0, std::string(what) + ": " + std::strerror(errno));
    _close(fd);
    RemoveFile(temp);
    return problems;
  };
  size_t done = 0;
  while (done < content.size()) {
    const size_t chunk = std::min<size_t>(content.size() - done, 1u << 30);
    const int n = _write(fd, content.data() + done, static_cast<unsigned>(chunk));
    if (n <= 0) return fail("cannot write");
    done += static_cast<size_t>(n);
  }
  if (_commit(fd) != 0) return fail("cannot flush to disk");
  if (_close(fd) != 0) {
    problems.AddError(path, 0, std::string("cannot close: ") + std::strerror(errno));
    RemoveFile(temp);
    return problems;
  }
  if (!RenameReplacing(temp, path)) {
    problems.AddError(path, 0, std::string("cannot replace: ") + std::strerror(errno));
    RemoveFile(temp);
    return problems;
  }
  return problems;
}

PathInfo StatPath(const std::string& path) {
  PathInfo info;
  // FILE_FLAG_BACKUP_SEMANTICS opens folders too.
  Handle file(CreateFileW(Wide(path).c_str(), FILE_READ_ATTRIBUTES,
                          FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE, nullptr,
                          OPEN_EXISTING, FILE_FLAG_BACKUP_SEMANTICS, nullptr));
  BY_HANDLE_FILE_INFORMATION st;
  if (file.h == INVALID_HANDLE_VALUE || !GetFileInformationByHandle(file.h, &st)) {
    // A folder or file this process may not open still exists.
    const DWORD attributes = GetFileAttributesW(Wide(path).c_str());
    if (attributes == INVALID_FILE_ATTRIBUTES) return info;
    info.exists = true;
    info.is_folder = (attributes & FILE_ATTRIBUTE_DIRECTORY) != 0;
    info.is_file = !info.is_folder;
    return info;
  }
  info.exists = true;
  info.is_folder = (st.dwFileAttributes & FILE_ATTRIBUTE_DIRECTORY) != 0;
  info.is_file = !info.is_folder && GetFileType(file.h) == FILE_TYPE_DISK;
  info.size = (static_cast<uint64_t>(st.nFileSizeHigh) << 32) | st.nFileSizeLow;
  info.mtime_ns = NanosecondsSinceEpoch(st.ftLastWriteTime);
  info.device = st.dwVolumeSerialNumber;
  info.inode = (static_cast<uint64_t>(st.nFileIndexHigh) << 32) | st.nFileIndexLow;
  return info;
}

bool MakeFolder(const std::string& path, unsigned /*mode*/) {
  if (CreateDirectoryW(Wide(path).c_str(), nullptr)) return true;
  LastError();
  return false;
}

std::string RealPath(const std::string& path) {
  Handle file(CreateFileW(Wide(path).c_str(), FILE_READ_ATTRIBUTES,
                          FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE, nullptr,
                          OPEN_EXISTING, FILE_FLAG_BACKUP_SEMANTICS, nullptr));
  if (file.h == INVALID_HANDLE_VALUE) return "";
  std::vector<wchar_t> buffer(MAX_PATH);
  for (;;) {
    const DWORD n =
        GetFinalPathNameByHandleW(file.h, buffer.data(), static_cast<DWORD>(buffer.size()), 0);
    if (n == 0) return "";
    if (n < buffer.size()) break;
    buffer.resize(n + 1);
  }
  std::string real = Utf8(buffer.data());
  // "\\?\C:\..." to "C:\...".
  if (real.rfind("\\\\?\\", 0) == 0) real = real.substr(4);
  return real;
}

bool RemoveFile(const std::string& path) {
  if (DeleteFileW(Wide(path).c_str())) return true;
  const DWORD error = GetLastError();
  return error == ERROR_FILE_NOT_FOUND || error == ERROR_PATH_NOT_FOUND;
}

std::FILE* OpenFile(const std::string& path, const char* mode) {
  return _wfopen(Wide(path).c_str(), Wide(mode).c_str());
}

int CreateTempFileBeside(const std::string& path, std::string* temp_path) {
  static unsigned counter = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    char suffix[48];
    std::snprintf(suffix, sizeof suffix, ".tmp.%lu.%u", GetCurrentProcessId(),
                  counter++ + GetTickCount());
    const std::string name = path + suffix;
    const int fd = _wopen(Wide(name).c_str(), _O_WRONLY | _O_CREAT | _O_EXCL | _O_BINARY,
                          _S_IREAD | _S_IWRITE);
    if (fd >= 0) {
      *temp_path = name;
      return fd;
    }
    if (errno != EEXIST) return -1;
  }
  return -1;
}

bool RenameReplacing(const std::string& from, const std::string& to) {
  if (MoveFileExW(Wide(from).c_str(), Wide(to).c_str(),
                  MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH)) {
    return true;
  }
  LastError();
  return false;
}

std::string ExecutableDir() {
  std::vector<wchar_t> buffer(MAX_PATH);
  for (;;) {
    const DWORD n = GetModuleFileNameW(nullptr, buffer.data(), static_cast<DWORD>(buffer.size()));
    if (n == 0) return "";
    if (n < buffer.size()) break;
    buffer.resize(buffer.size() * 2);
  }
  const std::string path = Utf8(buffer.data());
  const size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

std::string EnvironmentVariable(const char* name) {
  const std::wstring wide = Wide(name);
  const DWORD n = GetEnvironmentVariableW(wide.c_str(), nullptr, 0);
  if (n == 0) return "";
  std::vector<wchar_t> buffer(n);
  GetEnvironmentVariableW(wide.c_str(), buffer.data(), n);
  return Utf8(buffer.data());
}

std::vector<std::string> ProgramArguments(int argc, char** argv) {
  // Bytes out as they are: UTF-8 on a UTF-8 console, "\n" never "\r\n".
  SetConsoleOutputCP(CP_UTF8);
  _setmode(_fileno(stdout), _O_BINARY);
  _setmode(_fileno(stderr), _O_BINARY);
  int n = 0;
  wchar_t** wide = CommandLineToArgvW(GetCommandLineW(), &n);
  if (wide == nullptr) return std::vector<std::string>(argv, argv + argc);
  std::vector<std::string> args;
  for (int k = 0; k < n; ++k) args.push_back(Utf8(wide[k]));
  LocalFree(wide);
  return args;
}

bool StderrIsTerminal() { return _isatty(_fileno(stderr)) != 0; }

void LowerThreadPriority() {}

}  // namespace dactyl
