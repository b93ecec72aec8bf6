// libFuzzer target: deck bytes through a whole run (cli::run, as the executable runs it) to the
// listing and the JSON, in a temporary folder (on tmpfs, /dev/shm, when there is one: every output
// is fsynced). Every input gets a fresh tapes folder holding the
// C.D.F. and M.D.F. that Sample Problem 1 leaves (so mutated Segment 2, 3 and 4 decks find
// tapes to read, as samples 2 and 3 do after sample 1), and runs with --strict-limits: the 1976
// limits of Section 2.6 (100 system u-coordinates, 250 frequencies, ...) keep each input small.
//
// Acceptable: exit status 0 to 3 with a JSON document that parses (so it is valid UTF-8) and
// gives that status, and a listing for a successful run. Anything else (another exception out
// of the run, a crash, a sanitizer report, a missing or unreadable JSON) is a finding.
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dynalist/cli/run.hpp"

namespace {

namespace fs = std::filesystem;

fs::path g_folder;  // the fuzzer's own temporary folder (removed at exit)

[[noreturn]] void finding(const std::string& what, const std::string& output) {
  std::fprintf(stderr, "run_fuzz: %s\n%s\n", what.c_str(), output.c_str());
  std::abort();
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int run_dynalist(std::vector<std::string> args, std::string& output) {
  args.insert(args.begin(), "dynalist");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out;
  int status = -1;
  try {
    status = dynalist::cli::run(static_cast<int>(argv.size()), argv.data(), out, out);
  } catch (const std::exception& e) {
    finding(std::string("exception out of the run: ") + e.what(), out.str());
  }
  output = out.str();
  return status;
}

void remove_folder() {
  std::error_code ec;
  fs::remove_all(g_folder, ec);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Every output is fsynced: on a disk that is most of an input's time, on tmpfs nothing.
  std::error_code ec;
  const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
  std::string pattern = (base / "dynalist_run_fuzz.XXXXXX").string();
  if (!::mkdtemp(pattern.data())) {
    std::perror("run_fuzz: mkdtemp");
    std::abort();
  }
  g_folder = pattern;
  std::atexit(remove_folder);
  fs::create_directories(g_folder / "seed_tapes");
  std::string output;
  const int status = run_dynalist({"--quiet", "--no-plots", "--tapes", (g_folder / "seed_tapes").string(), "-o",
                                   (g_folder / "seed.lst").string(), DYNALIST_SOURCE_DIR "/decks/sample1.dat"},
                                  output);
  if (status != 0) finding("Sample Problem 1 does not run", output);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path deck = g_folder / "deck.dat", tapes = g_folder / "tapes", listing = g_folder / "deck.lst",
                 json = g_folder / "deck.json";
  fs::remove_all(tapes);
  fs::remove(listing);
  fs::remove(json);
  fs::create_directories(tapes);
  for (const char* tape : {"TAPE10", "TAPE11", "TAPE12"})  // the tapes only, not the folder's lock
    if (fs::exists(g_folder / "seed_tapes" / tape)) fs::copy_file(g_folder / "seed_tapes" / tape, tapes / tape);
  std::ofstream(deck, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));

  std::string output;
  const int status = run_dynalist({"--quiet", "--no-plots", "--strict-limits", "--tapes", tapes.string(), "-o",
                                   listing.string(), "--json", json.string(), deck.string()},
                                  output);
  if (status < 0 || status > 3) finding("exit status " + std::to_string(status), output);
  nlohmann::json results;
  try {
    results = nlohmann::json::parse(slurp(json));
  } catch (const std::exception& e) {
    finding(std::string("the JSON does not parse: ") + e.what(), output);
  }
  if (!results.contains("status") || results["status"] != status)
    finding("the JSON's status is not the exit status " + std::to_string(status), output);
  if (status == 0 && !fs::exists(listing)) finding("a successful run left no listing", output);
  return 0;
}
