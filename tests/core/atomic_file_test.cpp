#include "core/atomic_file.h"

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "core/error.h"

namespace fs = std::filesystem;
using namespace mjnav;

namespace {
fs::path Fresh(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("mjnav_test_" + name);
  fs::remove_all(p);
  return p;
}
}  // namespace

TEST_CASE("atomic writes leave the file or nothing", "[core]") {
  fs::path dir = Fresh("atomic");
  fs::create_directories(dir);
  WriteFileAtomic(dir / "a.txt", "hello");
  CHECK(ReadFile(dir / "a.txt") == "hello");
  WriteFileAtomic(dir / "a.txt", "again");
  CHECK(ReadFile(dir / "a.txt") == "again");
  REQUIRE_THROWS_WITH(WriteFileAtomic(dir / "missing" / "b.txt", "x"), Catch::Contains("cannot write"));
  int files = 0;
  for (auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  CHECK(files == 1);  // no temporary left behind
  fs::remove_all(dir);
}

TEST_CASE("a staging folder appears only on commit", "[core]") {
  fs::path final_dir = Fresh("staged");
  {
    StagingDir staging(final_dir);
    WriteFileAtomic(staging.path() / "x", "1");
    CHECK_FALSE(fs::exists(final_dir));
  }  // interrupted: nothing remains
  CHECK_FALSE(fs::exists(final_dir));
  int leftovers = 0;
  for (auto& e : fs::directory_iterator(final_dir.parent_path()))
    leftovers += e.path().filename().string().rfind("mjnav_test_staged", 0) == 0;
  CHECK(leftovers == 0);
  {
    StagingDir staging(final_dir);
    WriteFileAtomic(staging.path() / "x", "2");
    staging.Commit();
  }
  CHECK(ReadFile(final_dir / "x") == "2");
  {
    StagingDir staging(final_dir);  // replacing an existing folder
    WriteFileAtomic(staging.path() / "y", "3");
    staging.Commit();
  }
  CHECK(fs::exists(final_dir / "y"));
  CHECK_FALSE(fs::exists(final_dir / "x"));
  fs::remove_all(final_dir);
}

TEST_CASE("an unwritable output folder is refused with the flag named", "[core]") {
  fs::path file = Fresh("plainfile");
  WriteFileAtomic(file, "not a folder");
  REQUIRE_THROWS_WITH(EnsureWritableDir(file / "sub", "--out"),
                      Catch::StartsWith("--out " + (file / "sub").string() + ": cannot create directory"));
  fs::remove(file);
}

TEST_CASE("outputs never write through a link, a device or a FIFO", "[core]") {
  const fs::path dir = Fresh("nofollow");
  const fs::path outside = Fresh("nofollow_outside");
  fs::create_directories(dir);
  fs::create_directories(outside);
  WriteFileAtomic(outside / "user.txt", "keep");
  // A link as the output's name, and a link planted at the temporary name: neither is followed.
  fs::create_symlink(outside / "user.txt", dir / "out.txt");
  REQUIRE_THROWS_WITH(WriteFileAtomic(dir / "out.txt", "x"), Catch::Contains("out.txt: exists and is a symbolic link"));
  fs::create_symlink(outside / "user.txt", fs::path(dir / ("fresh.txt.tmp-" + std::to_string(::getpid()))));
  WriteFileAtomic(dir / "fresh.txt", "new");
  CHECK(ReadFile(dir / "fresh.txt") == "new");
  CHECK(ReadFile(outside / "user.txt") == "keep");
  REQUIRE(::mkfifo((dir / "fifo").c_str(), 0644) == 0);
  REQUIRE_THROWS_WITH(WriteFileAtomic(dir / "fifo", "x"), Catch::Contains("fifo: exists and is a FIFO"));
  // A device node of the test's own (never the machine's /dev/null, which a regression would replace).
  if (::geteuid() == 0 && ::mknod((dir / "null").c_str(), S_IFCHR | 0600, ::makedev(1, 3)) == 0)
    REQUIRE_THROWS_WITH(WriteFileAtomic(dir / "null", "x"), Catch::Contains("null: exists and is a character device"));
  fs::create_directories(dir / "folder");
  REQUIRE_THROWS_WITH(CheckReplaceable(dir / "folder"), Catch::Contains("exists and is a folder"));

  // Folders inside an output: a link anywhere below the root is refused, the root itself may be one.
  fs::create_directories(dir / "jobs");
  fs::create_directory_symlink(outside, dir / "jobs" / "linked");
  CheckNoLinkBelow(dir, dir / "jobs" / "real" / "x");
  REQUIRE_THROWS_WITH(CheckNoLinkBelow(dir, dir / "jobs" / "linked" / "x"),
                      Catch::Contains("linked: is a symbolic link inside"));
  REQUIRE_THROWS_WITH(CheckNoLinkBelow(dir, dir / ".." / "elsewhere"), Catch::Contains("is not inside"));
  EnsureRealDir(dir / "made");
  CHECK(fs::is_directory(dir / "made"));
  EnsureRealDir(dir / "made");
  REQUIRE_THROWS_WITH(EnsureRealDir(dir / "jobs" / "linked"), Catch::Contains("exists and is a symbolic link"));
  REQUIRE_THROWS_WITH(EnsureRealDir(dir / "fresh.txt"), Catch::Contains("expected a folder"));
  CHECK(ReadFile(outside / "user.txt") == "keep");
  fs::remove_all(dir);
  fs::remove_all(outside);
}
