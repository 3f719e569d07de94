// Saving never loses the file: a saver killed with SIGKILL at random moments, many times, always
// leaves a complete, loadable version on disk (never an older one than before), a .bak that is
// the version before it, and no more than the one temporary file of the save it was killed in
// (the next save removes it).

#include "model/base/AtomicFile.h"
#include "model/formats/ProjectFile.h"
#include "support/SyntheticFace.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <signal.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace mien::model
{
namespace
{

namespace fs = std::filesystem;

// Version k of the document: the base with k added expressions, so each save is larger.
Document version(int k)
{
  static const Document base =
    testing::makeSyntheticDocument({.targetVertices = 300, .musclePairs = 9, .eyeSegments = 8});
  Document doc = base;
  for (int i = 1; i <= k; ++i)
  {
    doc.library.add(Expression{.name = "Edit " + std::to_string(i),
                               .description = std::string(1000, 'x'),
                               .tags = {},
                               .values = {{"jaw", static_cast<float>(i)}}});
  }
  return doc;
}

int versionOf(const Document& doc)
{
  return doc.library.size() - version(0).library.size();
}

// The child: open the file, then edit and save, edit and save, ... until killed. It says when
// its first save is done, so that every kill lands among saves rather than before them.
[[noreturn]] void saveForever(const fs::path& file, int ready)
{
  int k = versionOf(loadProject(file).document);
  bool told = false;
  for (;;)
  {
    saveProject(version(++k), file);
    if (!told)
    {
      const char byte = 1;
      [[maybe_unused]] const ssize_t n = ::write(ready, &byte, 1);
      told = true;
    }
  }
}

TEST(AtomicSave, KilledMidSaveTheFileIsAlwaysACompleteVersion)
{
  std::string pattern = (fs::temp_directory_path() / "mien-kill-XXXXXX").string();
  const fs::path dir = ::mkdtemp(pattern.data());
  const fs::path file = dir / "face.mien";
  // Kills are spread over a few saves' time, measured here (sanitizer builds are far slower).
  const auto started = std::chrono::steady_clock::now();
  for (int i = 0; i < 3; ++i)
  {
    saveProject(version(0), file);
  }
  const auto saveTime =
    std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - started) / 3;
  std::mt19937 random(12345);
  int last = 0;
  int progressed = 0;
  constexpr int kills = 50;
  for (int kill = 0; kill < kills; ++kill)
  {
    int pipeEnds[2];
    ASSERT_EQ(::pipe(pipeEnds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      ::close(pipeEnds[0]);
      saveForever(file, pipeEnds[1]);
    }
    ::close(pipeEnds[1]);
    char byte = 0;
    ASSERT_EQ(::read(pipeEnds[0], &byte, 1), 1) << "the saver died before its first save";
    ::close(pipeEnds[0]);
    ::usleep(std::uniform_int_distribution<useconds_t>(0, static_cast<useconds_t>(4 * saveTime.count()))(random));
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the saver stopped on its own";

    // The file is complete and loads, as some version no older than the last one seen.
    const Document onDisk = loadProject(file).document;
    const int k = versionOf(onDisk);
    ASSERT_EQ(onDisk, version(k)) << "after kill " << kill;
    ASSERT_GE(k, last + 1) << "after kill " << kill << ": the child's first save is not there";
    progressed += k > last + 1 ? 1 : 0;
    last = k;
    // The .bak is the version before (or, killed between making it and the rename, the same).
    const int bak = versionOf(loadProject(backupPath(file)).document);
    EXPECT_TRUE(bak == k - 1 || bak == k) << "after kill " << kill << ": .bak is version " << bak << " of " << k;
    // At most the killed save's temporary file; earlier ones were removed by the next save.
    int others = 0;
    for (const auto& entry : fs::directory_iterator(dir))
    {
      const std::string name = entry.path().filename().string();
      others += name != "face.mien" && name != "face.mien.bak" ? 1 : 0;
    }
    EXPECT_LE(others, 2) << "after kill " << kill; // its temporary file and its .bak link
  }
  // Kills landed at different points: many children got past their second save.
  EXPECT_GT(progressed, kills / 4);
  // One more save cleans up whatever the last kill left.
  saveProject(version(last + 1), file);
  EXPECT_TRUE(strayTemporaryFiles(file).empty());
  std::vector<std::string> entries;
  for (const auto& entry : fs::directory_iterator(dir))
  {
    entries.push_back(entry.path().filename().string());
  }
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"face.mien", "face.mien.bak"}));
  fs::remove_all(dir);
}

TEST(AtomicSave, TheBackupIsThePreviousVersionAndAFailedSaveChangesNeither)
{
  std::string pattern = (fs::temp_directory_path() / "mien-bak-XXXXXX").string();
  const fs::path dir = ::mkdtemp(pattern.data());
  const fs::path file = dir / "face.mien";
  saveProject(version(1), file);
  EXPECT_FALSE(fs::exists(backupPath(file))); // nothing to keep on the first save
  saveProject(version(2), file);
  EXPECT_EQ(loadProject(backupPath(file)).document, version(1));
  EXPECT_EQ(loadProject(file).document, version(2));
  // A save whose file would not load back (an unreadable mesh path) is refused before the rename.
  Document broken = version(3);
  broken.meshPath = "missing.obj";
  try
  {
    saveProject(broken, file);
    FAIL() << "saved a project that does not load";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind(
                file.string() + ": not saved: " + file.string() + ": /mesh/path: cannot read the mesh", 0),
              0u)
      << e.what();
  }
  EXPECT_EQ(loadProject(file).document, version(2));
  EXPECT_EQ(loadProject(backupPath(file)).document, version(1));
  EXPECT_TRUE(strayTemporaryFiles(file).empty());
  // A temporary file left by a process that no longer exists is removed by the next save.
  const fs::path stray = dir / ".face.mien.saving-999999999-abcdef";
  std::ofstream(stray) << "half a proj";
  EXPECT_EQ(strayTemporaryFiles(file), std::vector<fs::path>{stray});
  // So is one whose process id now belongs to another process, started at another time (the
  // parent process, say, which runs but did not start at tick 1)...
  const std::string parent = std::to_string(::getppid());
  const fs::path reused = dir / (".face.mien.saving-" + parent + "-s1-abcdef");
  std::ofstream(reused) << "half a proj";
  // ... but not one of that running process at its real start time.
  std::ifstream statFile("/proc/" + parent + "/stat");
  const std::string stat((std::istreambuf_iterator<char>(statFile)), std::istreambuf_iterator<char>());
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i)
  {
  }
  const fs::path running = dir / (".face.mien.saving-" + parent + "-s" + field + "-abcdef");
  std::ofstream(running) << "half a proj";
  std::vector<fs::path> found = strayTemporaryFiles(file);
  std::sort(found.begin(), found.end());
  std::vector<fs::path> expected{reused, stray};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(found, expected);
  saveProject(version(3), file);
  EXPECT_FALSE(fs::exists(stray));
  EXPECT_FALSE(fs::exists(reused));
  EXPECT_TRUE(fs::exists(running)) << "a save in progress lost its temporary file";
  fs::remove(running);
  // A save killed after keeping the .bak and before replacing the file leaves the two as links
  // to one file; the next save's backup link must not stay behind (rename() of a link onto
  // another link of the same file does nothing).
  fs::remove(backupPath(file));
  fs::create_hard_link(file, backupPath(file));
  saveProject(version(4), file);
  std::vector<std::string> entries;
  for (const auto& entry : fs::directory_iterator(dir))
  {
    entries.push_back(entry.path().filename().string());
  }
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"face.mien", "face.mien.bak"}));
  EXPECT_EQ(loadProject(backupPath(file)).document, version(3));
  fs::remove_all(dir);
}

} // namespace
} // namespace mien::model
