#include "dynalist/cli/text_file.hpp"

#include "dynalist/core/output_file.hpp"

namespace dynalist::cli {

void write_text_atomic(const std::string& path, const std::string& text) { core::write_output_file(path, text); }

}  // namespace dynalist::cli
