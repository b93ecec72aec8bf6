#include "run_support.hpp"

#include <fstream>

namespace dynalist::testing {

DeckRun run_deck(const std::string& deck, const std::filesystem::path& tapes, const std::filesystem::path& out,
                 const std::string& extra) {
  namespace fs = std::filesystem;
  std::string stem = fs::path(deck).stem().string();
  fs::path lst = out / (stem + ".lst"), js = out / (stem + ".json");
  DeckRun r;
  r.status = run_command("cd " + std::string(DYNALIST_SOURCE_DIR) + " && " + DYNALIST_BINARY + " " + extra +
                             " --tapes " + tapes.string() + " -o " + lst.string() + " --json " + js.string() + " " + deck,
                         r.output);
  r.listing = read_file(lst.string());
  if (fs::exists(js)) r.json = nlohmann::json::parse(read_file(js.string()));
  return r;
}

}  // namespace dynalist::testing
