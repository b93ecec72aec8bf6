// Whole runs of the executable as a Unix user drives it: the deck from standard input (`-`), the
// listing and the JSON on standard output (`-o -`, `--json -`), outputs that would overwrite the
// deck, output paths checked before any case runs, and the tapes folder: created only by a run that
// writes before it reads, read from a read-only folder, a missing tape named with its folder.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/golden.hpp"
#include "support/temp_folder.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

const std::string kDecks = std::string(DYNALIST_SOURCE_DIR) + "/decks/";
const std::string kBinary = DYNALIST_BINARY;

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }

// `dynalist ARGS` in `dir` (stdout and stderr together in `output`, unless ARGS redirect them).
int dynalist(const fs::path& dir, const std::string& args, std::string& output) {
  return run_command("(cd " + quote(dir) + " && " + kBinary + " " + args + ")", output);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Sample Problem 1's title and its Segment 4 case alone: a run that only reads TAPE12.
std::string segment4_deck() {
  const std::string sp1 = read_file(kDecks + "sample1.dat");
  return sp1.substr(0, sp1.find('\n') + 1) + sp1.substr(sp1.find(" $START NTYPE=4"));
}

TEST(UnixHabits, ADeckFromStandardInputGivesTheSameListingAsTheFile) {
  TempFolder dir("unix_stdin");
  std::string out;
  ASSERT_EQ(dynalist(dir.path(), "--no-plots --tapes t1 -o file.lst " + kDecks + "sample1.dat", out), 0) << out;
  ASSERT_EQ(dynalist(dir.path(), "--no-plots --tapes t2 - < " + kDecks + "sample1.dat > pipe.lst", out), 0) << out;
  const std::string listing = read_file((dir / "file.lst").string());
  EXPECT_GT(listing.size(), 10000U);
  EXPECT_EQ(read_file((dir / "pipe.lst").string()), listing);
  // Messages name such a deck <stdin>.
  spit(dir / "bad.dat", " A TITLE\n $START NTYPE=1,NOSUCH=1,$END\n");
  EXPECT_EQ(dynalist(dir.path(), "--tapes t3 - < bad.dat", out), 1) << out;
  EXPECT_TRUE(contains(out, "<stdin>:2:")) << out;
  // So does dynalist sweep (Sample 4 has no wheelset and no Segment 3: a warning, then an error).
  EXPECT_EQ(dynalist(dir.path(), "sweep --quiet - < " + kDecks + "sample4.dat", out), 1) << out;
  EXPECT_TRUE(contains(out, "<stdin>: warning: the deck has no wheelset element")) << out;
}

TEST(UnixHabits, TheListingOnStandardOutputEqualsTheListingFile) {
  TempFolder dir("unix_o_dash");
  std::string out;
  ASSERT_EQ(dynalist(dir.path(), "--no-plots --tapes t1 -o file.lst " + kDecks + "sample4.dat", out), 0) << out;
  ASSERT_EQ(dynalist(dir.path(), "--no-plots --tapes t2 -o - " + kDecks + "sample4.dat > dash.lst", out), 0) << out;
  EXPECT_FALSE(fs::exists(dir / "-"));
  const std::string listing = read_file((dir / "file.lst").string());
  EXPECT_FALSE(listing.empty());
  EXPECT_EQ(read_file((dir / "dash.lst").string()), listing);
}

TEST(UnixHabits, JsonOnStandardOutputParses) {
  TempFolder dir("unix_json_dash");
  std::string out;
  ASSERT_EQ(dynalist(dir.path(), "--no-plots --tapes t -o run.lst --json - " + kDecks + "sample4.dat 2>err.txt > run.json", out), 0)
      << read_file((dir / "err.txt").string());
  EXPECT_FALSE(fs::exists(dir / "-"));
  const nlohmann::json j = nlohmann::json::parse(read_file((dir / "run.json").string()));
  EXPECT_EQ(j.at("status"), 0);
  EXPECT_EQ(j.at("cases").size(), 1U);
  EXPECT_FALSE(read_file((dir / "run.lst").string()).empty());
  // The JSON and the listing cannot share standard output.
  EXPECT_EQ(dynalist(dir.path(), "--no-plots --tapes t --json - " + kDecks + "sample4.dat", out), 1) << out;
  const std::string refusal = "--json - and the listing would both go to standard output: give the listing a file with -o FILE";
  EXPECT_TRUE(contains(out, "dynalist: error: " + refusal)) << out;
}

TEST(UnixHabits, AnOutputOverTheDeckIsRefusedAndTheDeckIsIntact) {
  TempFolder dir("unix_over_deck");
  const std::string deck = read_file(kDecks + "sample4.dat");
  spit(dir / "deck.dat", deck);
  fs::create_symlink("deck.dat", dir / "link.dat");
  fs::create_hard_link(dir / "deck.dat", dir / "hard.dat");
  std::string out;
  EXPECT_EQ(dynalist(dir.path(), "--tapes t -o deck.dat deck.dat", out), 1);
  EXPECT_TRUE(contains(out, "dynalist: error: -o deck.dat is the deck file deck.dat itself (the same file): the listing "
                            "would overwrite the deck"))
      << out;
  EXPECT_EQ(dynalist(dir.path(), "--tapes t -o link.dat deck.dat", out), 1) << out;  // through a link
  EXPECT_EQ(dynalist(dir.path(), "--tapes t -o deck.dat link.dat", out), 1) << out;
  EXPECT_EQ(dynalist(dir.path(), "--tapes t -o hard.dat deck.dat", out), 1) << out;  // another name, the same file
  EXPECT_EQ(dynalist(dir.path(), "--tapes t -o x.lst --json link.dat deck.dat", out), 1) << out;
  EXPECT_TRUE(contains(out, "--json link.dat is the deck file deck.dat itself")) << out;
  EXPECT_EQ(dynalist(dir.path(), "--tapes t -o deck.dat - < deck.dat", out), 1) << out;  // standard input is that file
  EXPECT_TRUE(contains(out, "is the deck file <stdin> itself")) << out;
  EXPECT_EQ(read_file((dir / "deck.dat").string()), deck);
  EXPECT_TRUE(fs::is_symlink(dir / "link.dat"));
  EXPECT_FALSE(fs::exists(dir / "t"));  // refused before the tapes were touched
  // A copy of the deck is another file: written.
  spit(dir / "copy.dat", deck);
  EXPECT_EQ(dynalist(dir.path(), "--tapes t -o copy.dat deck.dat", out), 0) << out;
  EXPECT_NE(read_file((dir / "copy.dat").string()), deck);
}

TEST(UnixHabits, OutputPathsAreCheckedBeforeAnyTapeIsWritten) {
  TempFolder dir("unix_paths_first");
  std::string out;
  // A PNG file where a PDF or a folder is needed: a usage error at once.
  EXPECT_EQ(dynalist(dir.path(), "--tapes t1 -o sp1.lst --plots single.png " + kDecks + "sample1.dat", out), 1) << out;
  const std::string rule = ": a plot path must end in .pdf (one PDF) or '/' (a folder of PNGs)";
  EXPECT_TRUE(contains(out, "dynalist: error: --plots single.png" + rule)) << out;
  EXPECT_FALSE(fs::exists(dir / "t1"));
  EXPECT_FALSE(fs::exists(dir / "sp1.lst"));
  // Plots or JSON into a folder that does not exist: the write error before any case runs.
  EXPECT_EQ(dynalist(dir.path(), "--tapes t2 -o sp1.lst --plots missing/sp1.pdf " + kDecks + "sample1.dat", out), 2) << out;
  EXPECT_TRUE(contains(out, "missing/sp1.pdf: error: cannot write (create missing/sp1.pdf.tmp): No such file or directory")) << out;
  EXPECT_EQ(dynalist(dir.path(), "--tapes t3 -o sp1.lst --json missing/sp1.json " + kDecks + "sample1.dat", out), 2) << out;
  EXPECT_TRUE(contains(out, "missing/sp1.json: error: cannot write (create missing/sp1.json.tmp): No such file or directory"))
      << out;
  fs::create_directory(dir / "folder.json");
  EXPECT_EQ(dynalist(dir.path(), "--tapes t4 -o sp1.lst --json folder.json " + kDecks + "sample1.dat", out), 2) << out;
  EXPECT_TRUE(contains(out, "folder.json: error: cannot write: Is a directory")) << out;
  // The listing into a folder (or a link to one): refused before the run, not at its rename.
  fs::create_directory_symlink("folder.json", dir / "folder.lst");
  EXPECT_EQ(dynalist(dir.path(), "--tapes t5 -o folder.lst " + kDecks + "sample1.dat", out), 2) << out;
  EXPECT_TRUE(contains(out, "folder.lst: error: cannot write: Is a directory")) << out;
  for (const char* tapes : {"t2", "t3", "t4", "t5"}) EXPECT_FALSE(fs::exists(dir / tapes)) << tapes;
  EXPECT_FALSE(fs::exists(dir / "sp1.lst"));
  EXPECT_TRUE(fs::is_empty(dir / "folder.json"));
}

TEST(UnixHabits, TwoOutputsThatAreOneFileAreRefusedBeforeAnyTapeIsWritten) {
  TempFolder dir("unix_one_file");
  fs::create_directories(dir / "sub");
  fs::create_directory_symlink("sub", dir / "via");
  std::string out;
  const std::string sp1 = " " + kDecks + "sample1.dat";
  const auto refused = [&](const std::string& args, const std::string& message) {
    EXPECT_EQ(dynalist(dir.path(), args, out), 1) << args << "\n" << out;
    EXPECT_TRUE(contains(out, "dynalist: error: " + message)) << args << "\n" << out;
  };
  refused("--tapes t -o x --json ./x" + sp1,
          "-o x and --json ./x are the same file: the listing and the JSON results would overwrite each other");
  refused("--tapes t -o sub/r.lst --json via/../sub/r.lst --no-plots" + sp1,
          "-o sub/r.lst and --json via/../sub/r.lst are the same file");
  refused("--tapes t -o x.pdf" + sp1,  // Sample 1 draws plots, by default beside the listing as x.pdf
          "-o x.pdf and the default plot file x.pdf are the same file: the listing and the plots would overwrite each other");
  refused("--tapes t -o l --json j.pdf --plots ./j.pdf" + sp1, "--json j.pdf and --plots ./j.pdf are the same file");
  refused("-o TAPE12" + sp1, "-o TAPE12 and --tapes ./TAPE12 are the same file: the listing and a tape would overwrite each other");
  refused("--tapes sub -o l --json via/TAPE10" + sp1, "--json via/TAPE10 and --tapes sub/TAPE10 are the same file");
  refused("--tapes t --json j" + sp1 + " > j", "standard output and --json j are the same file");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);  // both written directly into one pipe, mixed
  refused("--tapes t -o fifo --json ./fifo" + sp1, "-o fifo and --json ./fifo are the same file");
  for (const char* left : {"t", "x", "x.pdf", "j.pdf", "TAPE12", "sub/TAPE10", "l"}) EXPECT_FALSE(fs::exists(dir / left)) << left;
  EXPECT_TRUE(fs::is_empty(dir / "sub"));
  // Distinct files, or a device that takes any number of outputs: the run goes ahead.
  EXPECT_EQ(dynalist(dir.path(), "--tapes t -o x --json y --plots x.pdf" + sp1, out), 0) << out;
  EXPECT_EQ(dynalist(dir.path(), "--tapes t -o /dev/null --json /dev/null --no-plots" + sp1 + " > /dev/null", out), 0) << out;
}

TEST(UnixHabits, AMissingTapesFolderIsAnErrorForARunThatReadsAndIsNotCreated) {
  TempFolder dir("unix_tapes_missing");
  spit(dir / "seg4.dat", segment4_deck());
  std::string out;
  EXPECT_EQ(dynalist(dir.path(), "--no-plots --tapes mistyped -o seg4.lst seg4.dat", out), 2) << out;
  EXPECT_TRUE(contains(out, "mistyped: error: tapes folder not found: No such file or directory (the run reads a tape from "
                            "it; only a run that writes tapes before reading any creates the folder)"))
      << out;
  EXPECT_FALSE(fs::exists(dir / "mistyped"));
  // Sample 2 starts by editing the C.D.F. (Segment 2): it reads before it writes.
  EXPECT_EQ(dynalist(dir.path(), "--no-plots --tapes mistyped -o sp2.lst " + kDecks + "sample2.dat", out), 2) << out;
  EXPECT_FALSE(fs::exists(dir / "mistyped"));
}

TEST(UnixHabits, ARunThatWritesFirstCreatesTheTapesFolder) {
  TempFolder dir("unix_tapes_created");
  std::string out;
  EXPECT_EQ(dynalist(dir.path(), "--no-plots --tapes new/tapes -o sp4.lst " + kDecks + "sample4.dat", out), 0) << out;
  EXPECT_TRUE(fs::is_regular_file(dir / "new/tapes/TAPE11"));
}

TEST(UnixHabits, AMissingTapeIsNamedWithItsFolder) {
  TempFolder dir("unix_tape_missing");
  fs::create_directory(dir / "empty");
  spit(dir / "seg4.dat", segment4_deck());
  std::string out;
  EXPECT_EQ(dynalist(dir.path(), "--no-plots --tapes empty -o sp2.lst " + kDecks + "sample2.dat", out), 2) << out;
  EXPECT_TRUE(contains(out, "empty/TAPE10: error: TAPE10 not found in empty: run Segment 1 with NEWTAP=0 first, or place a "
                            "saved C.D.F. as TAPE10 in the tapes folder"))
      << out;
  EXPECT_FALSE(contains(out, "names no component")) << out;
  EXPECT_EQ(dynalist(dir.path() / "empty", "--no-plots -o ../seg4.lst ../seg4.dat", out), 2) << out;
  EXPECT_TRUE(contains(out, "./TAPE12: error: TAPE12 not found in the current folder: run Segment 1 with NFREE > 0 or "
                            "Segment 3 first"))
      << out;
}

// A read-only folder by a read-only bind mount in a user and mount namespace (unshare -rm), so
// the test means the same as root: a read-only file system refuses root too. The run that only
// reads TAPE12 works with no lock file (none can be made) and with one (a shared lock taken on a
// descriptor opened for reading), and its Segment 4 listing is the full run's.
TEST(UnixHabits, ASegment4RunReadsTapeTwelveFromAReadOnlyFolder) {
  TempFolder dir("unix_read_only");
  std::string out;
  ASSERT_EQ(dynalist(dir.path(), "--no-plots --tapes tapes -o sp1.lst " + kDecks + "sample1.dat", out), 0) << out;
  if (run_command("unshare -rm sh -c 'mount --bind " + dir.str() + " " + dir.str() + " && mount -o remount,bind,ro " +
                      dir.str() + "'",
                  out) != 0)
    GTEST_SKIP() << "no read-only bind mount in a user namespace here: " << out;
  spit(dir / "seg4.dat", segment4_deck());
  const fs::path tapes = dir / "tapes";
  const std::string run = "unshare -rm sh -c 'mount --bind " + tapes.string() + " " + tapes.string() +
                          " && mount -o remount,bind,ro " + tapes.string() + " && cd " + dir.str() +
                          " && touch tapes/probe 2>/dev/null; " + kBinary + " --no-plots --tapes tapes -o seg4.lst seg4.dat'";
  const std::string full = read_file((dir / "sp1.lst").string());
  for (const bool with_lock_file : {false, true}) {
    SCOPED_TRACE(with_lock_file ? "with a lock file" : "without a lock file");
    if (!with_lock_file) fs::remove(tapes / ".dynalist.lock");
    fs::remove(dir / "seg4.lst");
    EXPECT_EQ(run_command(run, out), 0) << out;
    EXPECT_FALSE(fs::exists(tapes / "probe"));  // the folder really was read-only
    EXPECT_EQ(fs::exists(tapes / ".dynalist.lock"), with_lock_file);
    const std::string listing = read_file((dir / "seg4.lst").string());
    const std::string response = listing.substr(listing.find("\n\n") + 1);  // after the card echo
    ASSERT_GT(response.size(), 1000U);
    EXPECT_EQ(full.substr(full.size() - response.size()), response);
    if (!with_lock_file) spit(tapes / ".dynalist.lock", "");
  }
}

TEST(UnixHabits, AnUnreadableDeckSaysWhy) {
  TempFolder dir("unix_deck_reasons");
  fs::create_directory(dir / "folder.dat");
  std::string out;
  EXPECT_EQ(dynalist(dir.path(), "missing.dat", out), 1) << out;
  EXPECT_TRUE(contains(out, "missing.dat: error: cannot read the deck file: No such file or directory")) << out;
  EXPECT_EQ(dynalist(dir.path(), "folder.dat", out), 1) << out;
  EXPECT_TRUE(contains(out, "folder.dat: error: cannot read the deck file: Is a directory")) << out;
  EXPECT_EQ(dynalist(dir.path(), "- < folder.dat", out), 1) << out;
  EXPECT_TRUE(contains(out, "<stdin>: error: cannot read the deck file: Is a directory")) << out;
  if (fs::exists("/proc/self/mem")) {  // opens as a regular file; reading its address 0 fails (EIO)
    EXPECT_EQ(dynalist(dir.path(), "/proc/self/mem", out), 1) << out;
    EXPECT_TRUE(contains(out, "/proc/self/mem: error: error while reading the deck file: Input/output error")) << out;
  }
  if (::geteuid() != 0) {  // root reads any file
    spit(dir / "secret.dat", read_file(kDecks + "sample4.dat"));
    fs::permissions(dir / "secret.dat", fs::perms::none);
    EXPECT_EQ(dynalist(dir.path(), "secret.dat", out), 1) << out;
    EXPECT_TRUE(contains(out, "secret.dat: error: cannot read the deck file: Permission denied")) << out;
  }
  EXPECT_TRUE(fs::is_empty(dir / "folder.dat"));
  EXPECT_FALSE(fs::exists(dir / "TAPE10"));
}

}  // namespace
}  // namespace dynalist::testing
