// SPDX-License-Identifier: MIT
#include "dactyl/app/file_chooser.h"

#include <gtk/gtk.h>

namespace dactyl::app {
namespace {

// GTK is started once a process, on the first chooser asked for (most
// sessions never need it); false when it cannot be (no display).
bool StartGtk() {
  static const bool started = [] {
    // GTK would set the C locale from the environment: the programs read
    // and print numbers with '.' whatever the user's language.
    gtk_disable_setlocale();
    return gtk_init_check(nullptr, nullptr) == TRUE;
  }();
  return started;
}

GtkFileChooserAction ActionOf(ChooserKind kind) {
  switch (kind) {
    case ChooserKind::kOpenFolder:
      return GTK_FILE_CHOOSER_ACTION_SELECT_FOLDER;
    case ChooserKind::kSaveFile:
      return GTK_FILE_CHOOSER_ACTION_SAVE;
    case ChooserKind::kOpenFile:
      break;
  }
  return GTK_FILE_CHOOSER_ACTION_OPEN;
}

void AddFilter(GtkFileChooser* chooser, const std::string& name,
               const std::vector<std::string>& patterns) {
  GtkFileFilter* filter = gtk_file_filter_new();  // The chooser takes it.
  gtk_file_filter_set_name(filter, name.c_str());
  for (const std::string& p : patterns) gtk_file_filter_add_pattern(filter, p.c_str());
  gtk_file_chooser_add_filter(chooser, filter);
}

// At most this many GTK events a frame, so that a flood of them cannot
// hold the program's window up.
constexpr int kEventsPerPoll = 200;

}  // namespace

struct FileChooser::Gtk {
  GtkFileChooserNative* dialog = nullptr;  // The chooser open, if any.
  std::optional<std::string> answer;       // Its answer, not yet taken.
  std::string why;

  // The dialog's "response" signal: accepted (a path) or not (cancelled,
  // closed).
  static void OnResponse(GtkNativeDialog* dialog, gint response, gpointer data) {
    auto* self = static_cast<Gtk*>(data);
    std::string path;
    if (response == GTK_RESPONSE_ACCEPT) {
      if (gchar* name = gtk_file_chooser_get_filename(GTK_FILE_CHOOSER(dialog))) {
        path = name;
        g_free(name);
      }
    }
    self->answer = path;
    self->Close();
  }

  void Close() {
    if (dialog == nullptr) return;
    g_signal_handlers_disconnect_by_data(dialog, this);
    gtk_native_dialog_destroy(GTK_NATIVE_DIALOG(dialog));
    g_object_unref(dialog);
    dialog = nullptr;
  }

  static void Pump() {
    for (int i = 0; i < kEventsPerPoll && g_main_context_iteration(nullptr, FALSE); ++i) {
    }
  }
};

FileChooser::FileChooser() : gtk_(std::make_unique<Gtk>()) {}

FileChooser::~FileChooser() {
  if (gtk_->dialog != nullptr) {
    gtk_->Close();
    Gtk::Pump();  // Its window goes now, not at the next chooser.
  }
}

bool FileChooser::Available() {
  if (StartGtk()) return true;
  gtk_->why = "no display for GTK's file chooser: type the path";
  return false;
}

const std::string& FileChooser::why() const { return gtk_->why; }

bool FileChooser::showing() const { return gtk_->dialog != nullptr; }

bool FileChooser::Show(const ChooserRequest& request) {
  if (showing() || !Available()) return false;
  const bool save = request.kind == ChooserKind::kSaveFile;
  GtkFileChooserNative* dialog = gtk_file_chooser_native_new(
      request.title.c_str(), nullptr, ActionOf(request.kind),
      save ? "_Save" : (request.kind == ChooserKind::kOpenFolder ? "_Select" : "_Open"), "_Cancel");
  GtkFileChooser* chooser = GTK_FILE_CHOOSER(dialog);
  gtk_native_dialog_set_modal(GTK_NATIVE_DIALOG(dialog), TRUE);
  gtk_file_chooser_set_local_only(chooser, TRUE);
  if (save) {
    gtk_file_chooser_set_do_overwrite_confirmation(chooser, TRUE);
    gtk_file_chooser_set_create_folders(chooser, TRUE);
  }
  if (request.kind == ChooserKind::kOpenFolder) gtk_file_chooser_set_create_folders(chooser, TRUE);
  if (!request.folder.empty() && g_file_test(request.folder.c_str(), G_FILE_TEST_IS_DIR)) {
    gtk_file_chooser_set_current_folder(chooser, request.folder.c_str());
  }
  if (save && !request.file_name.empty()) {
    gtk_file_chooser_set_current_name(chooser, request.file_name.c_str());
  }
  if (request.kind != ChooserKind::kOpenFolder && !request.patterns.empty()) {
    AddFilter(chooser, request.filter_name, request.patterns);
    AddFilter(chooser, "All files", {"*"});
  }
  g_signal_connect(dialog, "response", G_CALLBACK(Gtk::OnResponse), gtk_.get());
  gtk_->dialog = dialog;
  gtk_->answer.reset();
  gtk_native_dialog_show(GTK_NATIVE_DIALOG(dialog));
  return true;
}

std::optional<std::string> FileChooser::Poll() {
  if (gtk_->dialog == nullptr && !gtk_->answer) return std::nullopt;
  Gtk::Pump();
  std::optional<std::string> answer = std::move(gtk_->answer);
  gtk_->answer.reset();
  if (answer) Gtk::Pump();  // The closed chooser's window goes at once.
  return answer;
}

}  // namespace dactyl::app
