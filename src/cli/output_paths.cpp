#include "dynalist/cli/output_paths.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include "dynalist/core/output_file.hpp"
#include "dynalist/plot/plots.hpp"
#include "dynalist/report/csv_tables.hpp"

namespace dynalist::cli {
namespace {

using Output = NamedOutput;

bool is_file(const std::string& path) { return !path.empty() && path != kStandardOutput; }

std::string plot_path(const Options& options) { return options.plots.empty() ? default_plot_path(options) : options.plots; }

std::string tape_path(const std::string& folder, int tape) {
  const std::string name = "TAPE" + std::to_string(tape);
  return folder.empty() ? name : folder.back() == '/' ? folder + name : folder + "/" + name;
}

// The outputs of a run that are single files: the listing, the JSON, the plots' PDF (when drawn)
// and the three tapes. Standard output is one of them when it is a regular file (`> FILE`).
std::vector<Output> file_outputs(const Options& options, bool with_plots) {
  std::vector<Output> outputs;
  if (is_file(options.output)) outputs.push_back({"-o", options.output, "the listing"});
  if (is_file(options.json)) outputs.push_back({"--json", options.json, "the JSON results"});
  if (with_plots && plot::plot_target(plot_path(options)) == plot::PlotTarget::pdf)
    outputs.push_back({options.plots.empty() ? "the default plot file" : "--plots", plot_path(options), "the plots"});
  for (int tape : {10, 11, 12}) outputs.push_back({"--tapes", tape_path(options.tapes, tape), "a tape"});
  return outputs;
}

// What identifies the file a path would write: its device and inode when it exists (links
// followed: a link and the file it names count as one, although the writer replaces the link,
// so that no two outputs are told apart by a link alone), else the absolute path with the links
// of its existing folders resolved.
// A character device (a terminal, /dev/null) may take any number of outputs: such keys are never
// one file with another.
struct FileKey {
  bool exists = false;
  bool device = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string path;
  bool operator==(const FileKey& o) const {
    if (device || o.device) return false;
    return exists == o.exists && (exists ? dev == o.dev && ino == o.ino : path == o.path);
  }
};

FileKey existing_key(const struct stat& st) {
  FileKey key;
  key.exists = true;
  key.device = S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode);
  key.dev = st.st_dev;
  key.ino = st.st_ino;
  return key;
}

FileKey file_key(const std::string& path) {
  FileKey key;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return existing_key(st);
  std::error_code ec;
  std::filesystem::path full = std::filesystem::absolute(path, ec);  // weakly_canonical keeps "x" relative
  if (!ec) full = std::filesystem::weakly_canonical(full, ec);
  key.path = ec ? path : full.lexically_normal().string();
  return key;
}

}  // namespace

bool plots_wanted(const Options& options, const deck::Deck& deck) {
  if (options.no_plots) return false;
  for (const auto& c : deck.cases)
    if (c.ntype == 4 && c.start.integer("IPLOT") == 1) return true;
  return false;
}

std::string plot_path_error(const Options& options) {
  if (options.no_plots || options.plots.empty() || plot::plot_target(options.plots) != plot::PlotTarget::invalid) return {};
  return "--plots " + options.plots + ": a plot path must end in .pdf (one PDF) or '/' (a folder of PNGs)";
}

std::string deck_overwrite_error(const std::string& deck_path, const std::vector<NamedOutput>& outputs) {
  struct stat deck {};
  if (deck_path == deck::kStandardInput) {
    if (::fstat(STDIN_FILENO, &deck) != 0 || !S_ISREG(deck.st_mode)) return {};
  } else if (::stat(deck_path.c_str(), &deck) != 0) {
    return {};  // reading the deck says why
  }
  for (const Output& o : outputs) {
    struct stat st {};
    if (o.standard_output || ::stat(o.path.c_str(), &st) != 0 || st.st_dev != deck.st_dev ||
        st.st_ino != deck.st_ino)
      continue;
    const std::string deck_shown = deck::deck_name(deck_path);
    return o.option + " " + o.path + " is the deck file " + deck_shown + " itself (the same file): " + o.what +
           " would overwrite the deck";
  }
  return {};
}

std::string same_file_error(const std::vector<NamedOutput>& named) {
  std::vector<Output> outputs;
  std::vector<FileKey> keys;
  for (const Output& o : named) {
    if (!o.standard_output) {
      outputs.push_back(o);
      keys.push_back(file_key(o.path));
      continue;
    }
    // Standard output, already open: a file (`> FILE`) or a pipe, which --json /dev/stdout
    // would also reach, the two outputs mixed.
    struct stat out {};
    if (::fstat(STDOUT_FILENO, &out) != 0) continue;
    outputs.push_back(o);
    keys.push_back(existing_key(out));
  }
  for (std::size_t j = 1; j < outputs.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      if (!(keys[i] == keys[j])) continue;
      if (outputs[i].option == "--tapes" && outputs[j].option == "--tapes") continue;  // TAPE10..12 differ by name
      const auto shown = [](const Output& o) {
        return o.standard_output ? std::string("standard output") : o.option + " " + o.path;
      };
      return shown(outputs[i]) + " and " + shown(outputs[j]) + " are the same file: " + outputs[i].what + " and " +
             outputs[j].what + " would overwrite each other";
    }
  return {};
}

std::string outputs_error(const std::string& deck, const std::vector<NamedOutput>& outputs) {
  if (std::string e = deck_overwrite_error(deck, outputs); !e.empty()) return e;
  return same_file_error(outputs);
}

std::string outputs_error(const Options& options, bool with_plots) {
  std::vector<Output> outputs = file_outputs(options, with_plots);
  if (options.json == kStandardOutput)
    outputs.insert(outputs.begin(), {"--json", kStandardOutput, "the JSON results", true});
  else if (options.output.empty() || options.output == kStandardOutput)
    outputs.insert(outputs.begin(), {"-o", kStandardOutput, "the listing", true});
  return outputs_error(options.deck, outputs);
}

void check_outputs_writable(const Options& options, bool with_plots) {
  if (is_file(options.output)) core::check_output_path(options.output);
  if (is_file(options.json)) core::check_output_path(options.json);
  if (!options.csv.empty()) {
    bool exists = false;
    if (const int err = core::output_folder_error(options.csv, exists); err != 0)
      throw DataFileError(options.csv, std::string(exists ? "cannot write the CSV files: " : "cannot create the CSV folder: ") +
                                           std::strerror(err));
  }
  if (with_plots) plot::check_plot_path(plot_path(options));
}

void write_csv_tables(const std::string& dir, const nlohmann::json& cases) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir, ec))
    throw DataFileError(dir, "cannot create the CSV folder" + (ec ? ": " + ec.message() : std::string()));
  for (const report::CsvTable& t : report::csv_tables(cases))
    core::write_output_file((std::filesystem::path(dir) / t.name).string(), t.text);
}

}  // namespace dynalist::cli
