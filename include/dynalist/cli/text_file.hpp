// Results files (JSON, CSV) are written whole or not at all, through core::OutputFile.
#pragma once
#include <string>

namespace dynalist::cli {

// Throws DataFileError(path, reason) when the file cannot be written; nothing is left behind.
void write_text_atomic(const std::string& path, const std::string& text);

}  // namespace dynalist::cli
