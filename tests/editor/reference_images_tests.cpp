// SPDX-License-Identifier: MIT
// The letters' reference images: the sidecar references.json read and
// written with the alphabet's save (the gesture files untouched), its bad
// content reported with file, line and what is wrong while the rest loads,
// and every setting an undoable step.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>

#include "dactyl/editor/problem_list.h"
#include "dactyl/editor/session.h"
#include "dactyl/io/reference_images_io.h"
#include "test_util.h"

namespace dactyl::editor {
namespace {

using testing::ReadAll;
using testing::TempDir;
using testing::WriteAll;

std::string Sidecar(const std::string& references) {
  return "{\"format\": \"dactyl-reference-images\", \"version\": 1,\n\"references\": [\n" +
         references + "\n]}\n";
}

// The first problem whose message holds `text`, or nullptr.
const Problem* Find(const Problems& problems, const std::string& text) {
  for (const Problem& p : problems) {
    if (p.message.find(text) != std::string::npos) return &p;
  }
  return nullptr;
}

TEST(ReferenceImagesIoTest, FormatThenParseGivesTheSameReferences) {
  ReferenceImages refs;
  ReferenceImage a;
  a.image = "photos/a.jpg";
  a.placement = ReferencePlacement::kBeside;
  a.opacity = 0.3f;
  a.scale = 1.7f;
  a.offset_x = -0.25f;
  a.offset_y = 0.1f;
  refs.push_back({"A", a});
  refs.push_back({"Š", ReferenceImage{"/abs/š.png"}});
  const std::string text = FormatReferenceImages(refs);
  const Result<ReferenceImages> back = ParseReferenceImages(text, "references.json");
  ASSERT_TRUE(back.ok()) << back.problems.ToString();
  EXPECT_TRUE(back.problems.empty()) << back.problems.ToString();
  EXPECT_EQ(*back.value, refs);
  EXPECT_NE(text.find("\"placement\": \"beside\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"opacity\": 0.3,"), std::string::npos) << text;
}

TEST(ReferenceImagesIoTest, BadJsonAndAWrongHeaderAreErrorsWithTheLine) {
  Result<ReferenceImages> r = ParseReferenceImages("{\n\"format\": \n", "dir/references.json");
  EXPECT_FALSE(r.value.has_value());
  ASSERT_TRUE(r.problems.HasErrors());
  EXPECT_EQ(r.problems[0].path, "dir/references.json");
  r = ParseReferenceImages("{\"format\": \"dactyl-alphabet\", \"version\": 1}", "r.json");
  EXPECT_FALSE(r.value.has_value());
  EXPECT_NE(Find(r.problems, "'format' must be \"dactyl-reference-images\""), nullptr)
      << r.problems.ToString();
}

TEST(ReferenceImagesIoTest, ABadEntryIsDroppedAndTheRestLoads) {
  const std::string text = Sidecar(
      "{\"letter\": \"A\", \"image\": \"a.png\", \"opacity\": \"half\"},\n"
      "{\"letter\": \"B\", \"image\": \"b.png\", \"placement\": \"under\"},\n"
      "{\"letter\": \"C\", \"image\": \"c.png\", \"opacity\": 1.5, \"scale\": 0, \"tint\": 1},\n"
      "{\"letter\": \"C\", \"image\": \"again.png\"},\n"
      "{\"letter\": \"E\"},\n"
      "{\"letter\": \"H\", \"image\": \"h.png\"}");
  const Result<ReferenceImages> r = ParseReferenceImages(text, "references.json");
  ASSERT_TRUE(r.value.has_value()) << r.problems.ToString();
  ASSERT_EQ(r.value->size(), 2u) << r.problems.ToString();
  EXPECT_EQ((*r.value)[0].letter, "C");
  EXPECT_EQ((*r.value)[0].reference.opacity, 1.f);  // Out of range: the nearest.
  EXPECT_EQ((*r.value)[0].reference.scale, kMinReferenceScale);
  EXPECT_EQ((*r.value)[1].letter, "H");

  const Problem* p = Find(r.problems, "letter 'A': 'opacity' must be a number from 0 to 1");
  ASSERT_NE(p, nullptr) << r.problems.ToString();
  EXPECT_EQ(p->severity, Severity::kError);
  EXPECT_EQ(p->line, 3);
  EXPECT_EQ(p->ToString().rfind("references.json:3: error: ", 0), 0u) << p->ToString();
  p = Find(r.problems, "letter 'B': 'placement' must be \"behind\" or \"beside\"");
  ASSERT_NE(p, nullptr) << r.problems.ToString();
  EXPECT_EQ(p->line, 4);
  p = Find(r.problems, "letter 'C': 'opacity' 1.5 is out of range (0 to 1); 1 is used");
  ASSERT_NE(p, nullptr) << r.problems.ToString();
  EXPECT_EQ(p->severity, Severity::kWarning);
  EXPECT_NE(Find(r.problems, "letter 'C': 'scale' 0 is out of range (0.1 to 10); 0.1 is used"),
            nullptr);
  EXPECT_NE(Find(r.problems, "letter 'C': unknown key 'tint' ignored"), nullptr);
  EXPECT_NE(Find(r.problems, "letter 'C': a second reference image"), nullptr);
  EXPECT_NE(Find(r.problems, "letter 'E': 'image' must be the image file's path"), nullptr);
}

TEST(ReferenceImagesIoTest, AMissingImageAndOneThatIsNoImageAreSaidSo) {
  TempDir dir;
  std::system(
      ("cp '" + testing::TestData("reference/letter_a.png") + "' '" + dir.path() + "'").c_str());
  std::system(
      ("cp '" + testing::TestData("reference/letter_a.jpg") + "' '" + dir.path() + "'").c_str());
  WriteAll(dir.File("notes.png"), "not an image at all");
  EXPECT_EQ(ReferenceImageFileProblem(dir.path(), "letter_a.png"), "");
  EXPECT_EQ(ReferenceImageFileProblem(dir.path(), "letter_a.jpg"), "");
  EXPECT_EQ(ReferenceImageFileProblem(dir.path(), dir.File("letter_a.png")), "");
  EXPECT_EQ(ReferenceImageFileProblem(dir.path(), "gone.png"), "image 'gone.png' not found");
  EXPECT_EQ(ReferenceImageFileProblem(dir.path(), "notes.png"),
            "'notes.png' is not a PNG or JPEG image");
  EXPECT_EQ(ReferenceImageFileProblem(dir.path(), "."), "image '.' is not a file");
}

TEST(ReferenceImagesIoTest, PathsAreKeptRelativeToTheAlphabetFolder) {
  EXPECT_EQ(ReferenceImageRelativePath("/a/alphabet", "/a/alphabet/photos/x.png"), "photos/x.png");
  EXPECT_EQ(ReferenceImageRelativePath("/a/alphabet", "/a/photos/x.png"), "../photos/x.png");
  EXPECT_EQ(ReferenceImagePath("/a/alphabet", "photos/x.png"), "/a/alphabet/photos/x.png");
  EXPECT_EQ(ReferenceImagePath("/a/alphabet", "/b/x.png"), "/b/x.png");
}

// The fixture alphabet in a folder of its own, opened by a session.
class ReferenceSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("XDG_CONFIG_HOME", home_.File("config").c_str(), 1);
    unsetenv("DACTYL_RECOVERY_DIR");
    std::system(("cp -r '" + testing::FixtureDir() + "/.' '" + dir_.path() + "' && cp '" +
                 testing::TestData("reference/letter_a.png") + "' '" + dir_.path() + "'")
                    .c_str());
  }
  void TearDown() override { unsetenv("XDG_CONFIG_HOME"); }
  void Open(Session& session) {
    std::string why;
    ASSERT_TRUE(session.Open(dir_.path(), &why)) << why;
  }
  static LetterId Id(const Session& s, const std::string& name) {
    return s.doc().IdAt(s.doc().alphabet().FindLetter(name));
  }
  static void Set(Session& s, const std::string& name, std::optional<ReferenceImage> after,
                  const std::string& label) {
    const ReferenceImage* before = s.doc().Reference(Id(s, name));
    s.Execute(SetReference(Id(s, name),
                           before ? std::optional<ReferenceImage>(*before) : std::nullopt,
                           std::move(after), label));
  }

  TempDir home_;
  TempDir dir_;
};

TEST_F(ReferenceSessionTest, SavedWithTheAlphabetAndReadBackTheGesturesUntouched) {
  const std::string a_xml = ReadAll(dir_.File("A.xml"));
  {
    Session session(home_.File("recovery"));
    Open(session);
    EXPECT_FALSE(session.Save().problems.HasErrors());
    EXPECT_FALSE(testing::ReadAll(dir_.File("references.json")).size())
        << "a sidecar made for an alphabet without references";
    ReferenceImage a{"letter_a.png"};
    a.placement = ReferencePlacement::kBeside;
    a.opacity = 0.75f;
    Set(session, "A", a, "Reference image of A");
    EXPECT_TRUE(session.dirty());
    const Session::SaveResult saved = session.Save();
    ASSERT_EQ(saved.kind, Session::SaveResult::Kind::kSaved) << saved.status;
    EXPECT_EQ(saved.status, "Saved references.json");
    EXPECT_FALSE(session.dirty());
  }
  EXPECT_EQ(ReadAll(dir_.File("A.xml")), a_xml);
  const std::string sidecar = ReadAll(dir_.File("references.json"));
  EXPECT_NE(sidecar.find("\"image\": \"letter_a.png\""), std::string::npos) << sidecar;
  Session again(home_.File("recovery"));
  Open(again);
  EXPECT_TRUE(again.file_problems().empty()) << again.file_problems().ToString();
  const ReferenceImage* back = again.doc().Reference(Id(again, "A"));
  ASSERT_NE(back, nullptr);
  EXPECT_EQ(back->placement, ReferencePlacement::kBeside);
  EXPECT_EQ(back->opacity, 0.75f);
  EXPECT_EQ(again.doc().Reference(Id(again, "B")), nullptr);
  EXPECT_EQ(again.Save().status, "Nothing changed to save");
}

TEST_F(ReferenceSessionTest, SettingsAreUndoneAndASliderDragIsOneStep) {
  Session session(home_.File("recovery"));
  Open(session);
  Set(session, "A", ReferenceImage{"letter_a.png"}, "Reference image of A");
  session.history().Seal();
  ReferenceImage r{"letter_a.png"};
  for (float opacity : {0.6f, 0.7f, 0.8f}) {
    r.opacity = opacity;
    Set(session, "A", r, "Reference Opacity");
  }
  session.history().Seal();
  EXPECT_EQ(session.history().UndoLabel(), "Reference Opacity");
  EXPECT_EQ(session.doc().Reference(Id(session, "A"))->opacity, 0.8f);
  ASSERT_TRUE(session.Undo());
  EXPECT_EQ(session.doc().Reference(Id(session, "A"))->opacity, 0.5f);
  ASSERT_TRUE(session.Undo());
  EXPECT_EQ(session.doc().Reference(Id(session, "A")), nullptr);
  EXPECT_FALSE(session.dirty());
  ASSERT_TRUE(session.Redo());
  ASSERT_TRUE(session.Redo());
  EXPECT_EQ(session.doc().Reference(Id(session, "A"))->opacity, 0.8f);
  // A value past its range is taken as its limit.
  r.scale = 50;
  Set(session, "A", r, "Reference Scale");
  EXPECT_EQ(session.doc().Reference(Id(session, "A"))->scale, kMaxReferenceScale);
}

TEST_F(ReferenceSessionTest, ARenamedLetterKeepsItsImageAndADeletedOneGetsItBackWithUndo) {
  Session session(home_.File("recovery"));
  Open(session);
  Set(session, "A", ReferenceImage{"letter_a.png"}, "Reference image of A");
  session.history().Seal();
  const LetterId a = Id(session, "A");
  session.Execute(RenameLetter(session.doc(), a, "Ä", "Ä.xml"));
  session.history().Seal();
  ASSERT_EQ(session.doc().References().size(), 1u);
  EXPECT_EQ(session.doc().References()[0].letter, "Ä");
  session.Execute(DeleteLetter(session.doc(), a));
  EXPECT_TRUE(session.doc().References().empty());
  ASSERT_TRUE(session.Undo());
  ASSERT_NE(session.doc().Reference(a), nullptr);
  EXPECT_EQ(session.doc().Reference(a)->image, "letter_a.png");
}

TEST_F(ReferenceSessionTest, BadContentIsListedAndTheRestLoads) {
  WriteAll(dir_.File("references.json"),
           Sidecar("{\"letter\": \"A\", \"image\": \"letter_a.png\", \"opacity\": 2},\n"
                   "{\"letter\": \"B\", \"image\": \"missing.png\"},\n"
                   "{\"letter\": \"C\", \"image\": \"A.xml\"},\n"
                   "{\"letter\": \"Q\", \"image\": \"letter_a.png\"}"));
  Session session(home_.File("recovery"));
  Open(session);
  ASSERT_NE(session.doc().Reference(Id(session, "A")), nullptr);
  EXPECT_EQ(session.doc().Reference(Id(session, "A"))->opacity, 1.f);
  const Problems& file = session.file_problems();
  EXPECT_NE(Find(file, "letter 'A': 'opacity' 2 is out of range"), nullptr) << file.ToString();
  const Problem* q = Find(file, "letter 'Q' is not in the alphabet");
  ASSERT_NE(q, nullptr) << file.ToString();
  EXPECT_EQ(q->path, dir_.File("references.json"));
  // The images are checked on the document as it is.
  const Problems images = ReferenceImageProblems(session.doc());
  ASSERT_EQ(images.size(), 2u) << images.ToString();
  EXPECT_EQ(images[0].ToString(),
            dir_.File("references.json") + ": error: letter 'B': image 'missing.png' not found");
  EXPECT_EQ(images[1].message, "letter 'C': 'A.xml' is not a PNG or JPEG image");
  // The entries kept (a missing image may come back) are saved as they were.
  EXPECT_EQ(session.Save().status, "Nothing changed to save");
}

TEST_F(ReferenceSessionTest, AnUnreadableSidecarIsNeverWrittenOver) {
  const std::string broken = "{\"format\": \"dactyl-reference-images\", \"version\": 1, [";
  WriteAll(dir_.File("references.json"), broken);
  Session session(home_.File("recovery"));
  Open(session);
  ASSERT_TRUE(session.file_problems().HasErrors());
  EXPECT_EQ(session.file_problems()[0].path, dir_.File("references.json"));
  Set(session, "A", ReferenceImage{"letter_a.png"}, "Reference image of A");
  const Session::SaveResult saved = session.Save();
  EXPECT_EQ(saved.kind, Session::SaveResult::Kind::kFailed);
  EXPECT_NE(Find(saved.problems, "not written: the reference images could not be read"), nullptr)
      << saved.problems.ToString();
  EXPECT_EQ(ReadAll(dir_.File("references.json")), broken);
}

}  // namespace
}  // namespace dactyl::editor
