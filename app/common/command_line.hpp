#pragma once
// What the command-line programs rotlab and rotlab-serve (`rotlab serve`, handed over) share:
// the arguments as CLI11 gets them, CLI11's errors as UsageError, writing to stdout with its
// failures as IoError, and main()'s mapping of errors to messages and exit codes. Header-only;
// the program links CLI11.

#include "usage_error.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = InputError::kExitCode;

inline bool looksLikeNegativeNumber(const std::string& arg) {
  return arg.size() > 1 && arg[0] == '-' && (std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.');
}

/// CLI11 takes "-1,0,0,30" for a short option, so "--axis-angle -1,0,0,30" would fail; rotlab
/// has no short options, so a negative number after a long option is joined to it with "=".
inline std::vector<std::string> joinNegativeNumbers(const std::vector<std::string>& args) {
  std::vector<std::string> joined;
  for (const auto& arg : args) {
    if (!joined.empty() && looksLikeNegativeNumber(arg) && joined.back().rfind("--", 0) == 0 &&
        joined.back().find('=') == std::string::npos && joined.back().size() > 2) {
      joined.back() += "=" + arg;
    } else {
      joined.push_back(arg);
    }
  }
  return joined;
}

/// What is wrong with `text` as the value of an integer option taking `lo` ... `hi`, or "" when
/// it is such a whole number: the value as written and the range, also for "abc", "1e20" and
/// numbers beyond long long (which CLI11 alone would name vaguely or saturate).
/// A whole number as written on a command line of rotlab's programs: one sign at most ('+' or
/// '-') and decimal digits, nothing else ("+5" is 5; "+-5", " 5" and "5x" are none). A number
/// beyond long long is saturated to its end, so that a caller's range check refuses it by name.
inline std::optional<long long> readWholeNumber(std::string_view text) {
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);  // "+5" is 5
  if (digits.empty() || (digits.front() == '-' && digits.size() != text.size())) return std::nullopt;  // "+-5"
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ptr != digits.data() + digits.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) return digits.front() == '-' ? LLONG_MIN : LLONG_MAX;
  if (ec != std::errc{}) return std::nullopt;
  return value;
}

inline std::string wholeNumberProblem(const std::string& text, long long lo, long long hi) {
  const std::optional<long long> value = readWholeNumber(text);
  if (value && *value >= lo && *value <= hi) return {};
  return "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" + text + "'";
}

/// The validator of every integer option of rotlab's programs: wholeNumberProblem(text, lo, hi).
/// CLI11 prefixes its message with the option ("--threads: must be a whole number ..."); --help
/// shows the range after the option's name ("--threads N:INT in [1 - 256]").
inline CLI::Validator wholeNumber(long long lo, long long hi) {
  return CLI::Validator([lo, hi](std::string& text) { return wholeNumberProblem(text, lo, hi); },
                        "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]", "");
}

/// Parses `args` (the arguments after the program's name) into `app`. Returns true when the
/// command is to run; false after --help or --version, which CLI11 has printed. A parse error
/// is thrown as UsageError naming the problem and `where_for_help()` (the command whose --help
/// to see).
template <typename WhereForHelp>
bool parseArguments(CLI::App& app, const std::vector<std::string>& args, WhereForHelp where_for_help) {
  std::vector<std::string> reversed = joinNegativeNumbers(args);
  std::reverse(reversed.begin(), reversed.end());  // CLI11 parses a reversed vector
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version
      app.exit(e);
      return false;
    }
    throw UsageError(std::string(e.what()) + " (see `" + where_for_help() + " --help`)");
  }
  return true;
}

/// Writes all of `text` to stdout; throws IoError with the system's reason when it cannot
/// (a full disk behind `> file`, a closed stdout).
inline void writeStdout(std::string_view text) {
  if (!text.empty() && std::fwrite(text.data(), 1, text.size(), stdout) != text.size())
    throw IoError(std::string("cannot write to standard output: ") + std::strerror(errno));
}

/// Flushes stdout; throws IoError as writeStdout() does. main() calls it last: a full disk
/// behind `> file` is an error, not a silent loss.
inline void flushStdout() {
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
    throw IoError(std::string("cannot write to standard output: ") + std::strerror(errno));
}

/// main(): runs `body` (returning the exit status) and maps what it throws: every rotlab::Error
/// to its message ("rotlab: error: ...") and exitCode(); anything else is a bug, an internal
/// error with exit status 1.
template <typename Body>
int runReportingErrors(Body body) {
  try {
    return body();
  } catch (const rotlab::Error& e) {
    std::fprintf(stderr, "rotlab: error: %s\n", e.what());
    return e.exitCode();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotlab: internal error: %s\n", e.what());
    return kExitInternal;
  } catch (...) {
    std::fprintf(stderr, "rotlab: internal error\n");
    return kExitInternal;
  }
}

}  // namespace rotlab::cli
