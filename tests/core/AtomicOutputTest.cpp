// camctl::AtomicOutput: an output appears only when complete, keeps the permissions of the
// file it replaces, never replaces a folder, device, FIFO or an input, and its temporaries
// go on every path — discard, destruction, and removeTemporaries() (the signal handlers').
#include "camctl/AtomicOutput.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "TestFiles.h"
#include "camctl/Error.h"

namespace fs = std::filesystem;
using camctl::AtomicOutput;

namespace {

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string errorOf(const fs::path& path) {
  try {
    AtomicOutput output(path, "thing");
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return "<accepted>";
}

}  // namespace

TEST(AtomicOutput, AppearsOnlyOnCommitUnderAHiddenNameWithTheExtension) {
  camctl_test::TempFolder folder;
  const fs::path final = folder.path() / "out.csv";
  {
    AtomicOutput output(final);
    EXPECT_EQ(output.temporary().parent_path(), folder.path());
    EXPECT_EQ(output.temporary().extension(), ".csv");
    EXPECT_EQ(output.temporary().filename().string().rfind(".out.tmp-", 0), 0u);
    output.write("a,b\n1,2\n");
    EXPECT_FALSE(fs::exists(final));
    output.commit();
    EXPECT_TRUE(output.committed());
  }
  EXPECT_EQ(read(final), "a,b\n1,2\n");
  EXPECT_EQ(camctl_test::listing(folder.path()), (std::vector<std::string>{"out.csv"}));
  {
    AtomicOutput uncommitted(final);  // destroyed without commit: the old file stays
    uncommitted.write("half");
  }
  EXPECT_EQ(read(final), "a,b\n1,2\n");
  EXPECT_EQ(camctl_test::listing(folder.path()), (std::vector<std::string>{"out.csv"}));
}

TEST(AtomicOutput, KeepsThePermissionsOfTheFileItReplaces) {
  camctl_test::TempFolder folder;
  const fs::path final = folder.path() / "secret.txt";
  std::ofstream(final) << "old";
  fs::permissions(final, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  AtomicOutput output(final);
  output.write("new");
  output.commit();
  EXPECT_EQ(fs::status(final).permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(read(final), "new");
}

TEST(AtomicOutput, NeverReplacesAFolderADeviceAFifoOrAnInput) {
  camctl_test::TempFolder folder;
  EXPECT_NE(errorOf(folder.path()).find("is a directory"), std::string::npos);
  EXPECT_NE(errorOf("/dev/null").find("is not a regular file"), std::string::npos);
  const fs::path fifo = folder.path() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(errorOf(fifo).find("is not a regular file"), std::string::npos);
  EXPECT_NE(errorOf(folder.path() / "missing" / "x.txt").find("does not exist"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty file name"), std::string::npos);
  EXPECT_EQ(errorOf(folder.path() / "x.txt").rfind("<accepted>", 0), 0u);
  // The input itself, by name or through a link: refused, the input untouched, no temporary.
  const fs::path input = folder.path() / "scene.osgt", link = folder.path() / "link.osgt";
  std::ofstream(input) << "scene";
  fs::create_symlink(input, link);
  for (const fs::path& output : {input, link}) {
    try {
      AtomicOutput out(output, "roadmap file");
      out.refuseInput(input);
      FAIL() << "accepted " << output;
    } catch (const camctl::Error& e) {
      EXPECT_NE(std::string(e.what()).find("is the input"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("cannot write roadmap file '", 0), 0u) << e.what();
    }
  }
  EXPECT_EQ(read(input), "scene");
  AtomicOutput other(folder.path() / "other.osgt");
  EXPECT_NO_THROW(other.refuseInput(input));
  EXPECT_NO_THROW(other.refuseInput(folder.path() / "not-there.osgt"));
  other.discard();
  EXPECT_EQ(camctl_test::listing(folder.path()),
            (std::vector<std::string>{"link.osgt", "pipe", "scene.osgt"}));
}

TEST(AtomicOutput, RemoveTemporariesTakesEveryLiveTemporary) {
  camctl_test::TempFolder folder;
  AtomicOutput a(folder.path() / "a.png"), b(folder.path() / "b.mp4");
  AtomicOutput done(folder.path() / "done.txt");
  done.write("kept");
  done.commit();
  EXPECT_TRUE(fs::exists(a.temporary()) && fs::exists(b.temporary()));
  AtomicOutput::removeTemporaries();  // what a signal handler calls
  EXPECT_FALSE(fs::exists(a.temporary()));
  EXPECT_FALSE(fs::exists(b.temporary()));
  EXPECT_EQ(read(folder.path() / "done.txt"), "kept");
}

TEST(AtomicOutput, AShortWriteIsAnError) {
  ASSERT_TRUE(fs::exists("/dev/full"));  // Linux always has it
  // /dev/full answers every write with ENOSPC: the disk-full case.
  camctl_test::TempFolder folder;
  AtomicOutput output(folder.path() / "x.bin");
  fs::remove(output.temporary());
  fs::create_symlink("/dev/full", output.temporary());
  try {
    output.write(std::string(1 << 16, 'x'));
    FAIL() << "no error";
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("write failed"), std::string::npos) << e.what();
  }
}
