// Outputs are checked before any work starts, so that an hour of work never ends in "cannot
// write": each refusal names the option, the path and what is wrong with it (UsageError).
#pragma once

#include <initializer_list>
#include <string>

namespace mesen::app::cli {

// An output file: not a folder; its folder exists, is a folder and is writable; its extension is
// one of extensions (lower case, with the dot, compared without case; none given = any). An
// existing file is allowed: it is replaced.
void check_output_file(const std::string& option, const std::string& path,
                       std::initializer_list<const char*> extensions = {});

// An output folder: made with its parents if missing, then a writable folder.
void prepare_output_dir(const std::string& option, const std::string& path);

}  // namespace mesen::app::cli
