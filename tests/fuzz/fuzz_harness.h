#pragma once
// What every fuzz target asks of an input: it ends in a valid result, or in one clear line (the
// `error` a reader returns, or the std::exception the command line prints before exit 2).
// Anything else aborts, which libFuzzer and the corpus replay report as a crash: an empty or
// multi-line message, an allocation the input's size does not justify (std::bad_alloc,
// std::length_error), or any other exception type.
#include <sys/types.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cmerl::fuzz {

[[noreturn]] inline void Crash(const std::string& why) {
  std::fprintf(stderr, "fuzz: %s\n", why.c_str());
  std::abort();
}

inline void ExpectOneLine(const std::string& message) {
  if (message.empty()) Crash("rejected with an empty message");
  if (message.find('\n') != std::string::npos) Crash("a message of several lines: " + message);
}

// Runs `parse`, which returns whether the input was accepted and sets `error` when not.
inline bool Outcome(const std::function<bool(std::string* error)>& parse) {
  std::string error;
  try {
    if (parse(&error)) return true;
  } catch (const std::bad_alloc&) {
    Crash("std::bad_alloc: an allocation the input's size does not justify");
  } catch (const std::length_error& e) {
    Crash(std::string("std::length_error: ") + e.what());
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    Crash("an exception that is not a std::exception");
  }
  ExpectOneLine(error);
  return false;
}

// A folder of this process's own, emptied before each input.
inline std::filesystem::path FreshScratch() {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("cmerl_fuzz_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void WriteFile(const std::filesystem::path& path, std::string_view bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// An input of several files: their texts separated by lines "%%".
inline std::vector<std::string_view> Sections(std::string_view data, std::size_t count) {
  std::vector<std::string_view> out;
  constexpr std::string_view kSeparator = "\n%%\n";
  while (out.size() + 1 < count) {
    const auto at = data.find(kSeparator);
    if (at == std::string_view::npos) break;
    out.push_back(data.substr(0, at));
    data.remove_prefix(at + kSeparator.size());
  }
  out.push_back(data);
  out.resize(count);
  return out;
}

}  // namespace cmerl::fuzz
