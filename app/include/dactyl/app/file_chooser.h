// SPDX-License-Identifier: MIT
// The desktop's own file chooser (GTK 3's GtkFileChooserNative: the XDG
// portal's dialog where GTK uses one, else GTK's own window), for the
// programs' path fields. It runs beside the program's window without
// blocking it: Show() opens it, and Poll(), called once a frame, lets it
// work and hands back its answer once it is closed. GTK starts on the
// first use; without a display it cannot, and Available() says so, so that
// a typed path is the only way left.
#ifndef DACTYL_APP_FILE_CHOOSER_H_
#define DACTYL_APP_FILE_CHOOSER_H_

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dactyl::app {

// What a chooser picks.
enum class ChooserKind {
  kOpenFolder,  // An existing folder (or one the chooser creates).
  kOpenFile,    // An existing file.
  kSaveFile,    // A file to write; the chooser asks before one is replaced.
};

struct ChooserRequest {
  ChooserKind kind = ChooserKind::kOpenFile;
  std::string title;      // Its window's title.
  std::string folder;     // Where it starts; empty or missing: where GTK starts.
  std::string file_name;  // kSaveFile: the name it proposes (no folder).
  // The files it lists first (kOpenFile, kSaveFile): a name ("Text
  // files") and glob patterns ("*.txt"); "All files" is always offered.
  std::string filter_name;
  std::vector<std::string> patterns;
};

// A chooser of files (kOpenFile, kSaveFile) titled `title`, listing first
// those `patterns` match (`filter_name`).
inline ChooserRequest FilesRequest(ChooserKind kind, std::string title, std::string filter_name,
                                   std::vector<std::string> patterns) {
  ChooserRequest request;
  request.kind = kind;
  request.title = std::move(title);
  request.filter_name = std::move(filter_name);
  request.patterns = std::move(patterns);
  return request;
}

class FileChooser {
 public:
  FileChooser();
  ~FileChooser();  // Closes a chooser still open, without an answer.
  FileChooser(const FileChooser&) = delete;
  FileChooser& operator=(const FileChooser&) = delete;

  // Starts GTK on the first call; true when a chooser can be shown. When
  // not, why() says why ("no display for GTK").
  bool Available();
  const std::string& why() const;
  // Opens a chooser as `request` says; false when none can be shown or
  // one is open already.
  bool Show(const ChooserRequest& request);
  bool showing() const;
  // Handles the desktop's pending events (the chooser's input and drawing).
  // Once the chooser is closed, returns its answer, once: the chosen path,
  // or an empty string when it was cancelled. Nothing while it is open or
  // when none was shown.
  std::optional<std::string> Poll();

 private:
  struct Gtk;
  std::unique_ptr<Gtk> gtk_;
};

}  // namespace dactyl::app

#endif  // DACTYL_APP_FILE_CHOOSER_H_
