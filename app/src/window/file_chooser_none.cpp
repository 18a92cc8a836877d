// SPDX-License-Identifier: MIT
// The file chooser of a build without GTK 3 (DACTYL_GTK=OFF, the Windows
// build): never available, so the path fields are typed.
#include "dactyl/app/file_chooser.h"

namespace dactyl::app {

struct FileChooser::Gtk {
  std::string why = "this build has no file chooser (built without GTK 3): type the path";
};

FileChooser::FileChooser() : gtk_(std::make_unique<Gtk>()) {}
FileChooser::~FileChooser() = default;

bool FileChooser::Available() { return false; }
const std::string& FileChooser::why() const { return gtk_->why; }
bool FileChooser::showing() const { return false; }
bool FileChooser::Show(const ChooserRequest& /*request*/) { return false; }
std::optional<std::string> FileChooser::Poll() { return std::nullopt; }

}  // namespace dactyl::app
