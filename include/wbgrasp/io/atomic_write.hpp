// wbgrasp: writing a file so that it is never seen half-written.
#pragma once

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <string_view>
#include <system_error>

#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/result.hpp"

namespace wbgrasp::io {

/// Writes `contents` to `file` atomically: the bytes go to a new temporary file in the same
/// directory (".<name>.tmp-<random>"), which is then renamed over `file` (std::filesystem::rename,
/// atomic on POSIX file systems). On any error the temporary is removed and `file` is left as it
/// was: either the old file or no file, never part of the new one. The directory must exist; an
/// existing `file` is replaced. Not synced to disk: atomic against the process failing, not
/// against the machine losing power.
/// @return success, or an Error "<file>: cannot write: <reason>" (the file as given).
inline Result<void> write_file_atomically(const std::filesystem::path& file, std::string_view contents) {
  namespace fs = std::filesystem;
  const std::string name = file.string();
  auto failure = [&](const std::string& reason) { return Error{located(name, "", "cannot write: " + reason)}; };
  auto reason = [](int err) { return std::error_code(err, std::generic_category()).message(); };
  if (file.filename().empty()) return failure("not a file name");

  const fs::path dir = file.parent_path();
  std::random_device entropy;
  fs::path temp;
  std::FILE* f = nullptr;
  int err = 0;
  for (int attempt = 0; attempt < 100 && f == nullptr; ++attempt) {
    char suffix[24];
    std::snprintf(suffix, sizeof suffix, ".tmp-%08x", static_cast<unsigned>(entropy()));
    std::string name(".");
    name.append(file.filename().string()).append(suffix);
    temp = dir / name;
    f = std::fopen(temp.string().c_str(), "wbx");  // "x": fail if it exists, never clobber another writer's file
    err = errno;
    if (f == nullptr && err != EEXIST) break;
  }
  if (f == nullptr) return failure(reason(err));

  const bool written = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  err = errno;
  const bool flushed = written && std::fflush(f) == 0;
  if (written && !flushed) err = errno;
  const bool closed = std::fclose(f) == 0;
  if (written && flushed && !closed) err = errno;
  std::error_code ec;
  if (!(written && flushed && closed)) {
    fs::remove(temp, ec);
    return failure(reason(err));
  }
  fs::rename(temp, file, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    return failure(ec.message());
  }
  return {};
}

}  // namespace wbgrasp::io
