// rotlab convert --batch FILE: one text-form rotation per line in, one JSON line per line out.
//
// Streams: a line is read into one reused buffer and its JSON appended to one reused output
// buffer, flushed in 64 KiB blocks, so 10^5 lines take about as long as their conversions.
// A line is at most kMaxLineBytes long (a CRLF line's \r included): a text form is one short
// line (a matrix at full precision is ~250 bytes), and without a cap `--batch /dev/zero` or a
// binary file would be read into memory until the machine runs out of it.
#include "cli.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "output.hpp"

#include <rotlab/support/text.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::cli {
namespace {

constexpr std::streamsize kMaxLineBytes = 1 << 16;

enum class LineRead { Line, End, TooLong };

// The next line (without its '\n') into `line`, which views `buffer`.
LineRead readLine(std::istream& in, std::vector<char>& buffer, std::string_view& line) {
  in.getline(buffer.data(), static_cast<std::streamsize>(buffer.size()));  // stores <= size - 1
  const std::streamsize extracted = in.gcount();
  if (in.bad() || (extracted == 0 && in.eof())) return LineRead::End;
  if (in.fail() && !in.eof()) return LineRead::TooLong;  // size - 1 characters and no '\n' yet
  const bool newline_extracted = !in.eof();
  line = std::string_view(buffer.data(), static_cast<std::size_t>(extracted - (newline_extracted ? 1 : 0)));
  return LineRead::Line;
}

}  // namespace

int runBatch(const ConvertOptions& options) {
  const Selection selection = parseConvertSelection(options);
  std::ifstream file;
  std::istream* in = &std::cin;
  if (options.batch != "-") {
    file.open(options.batch);
    if (!file) throw IoError("cannot open the batch file '" + options.batch + "': " + std::strerror(errno));
    in = &file;
  } else {
    std::ios::sync_with_stdio(false);  // stdin is read only through std::cin from here on
  }

  std::vector<char> line_buffer(static_cast<std::size_t>(kMaxLineBytes) + 1);
  std::string_view line;
  std::string out;
  constexpr std::size_t kFlushBytes = 1 << 16;
  out.reserve(2 * kFlushBytes);
  long long line_number = 0;
  long long converted = 0;
  long long failed = 0;
  for (;;) {
    const LineRead read = readLine(*in, line_buffer, line);
    if (read == LineRead::End) break;
    ++line_number;
    if (read == LineRead::TooLong) {
      writeStdout(out);  // the lines before it are converted
      flushStdout();
      if (failed > 0) std::fprintf(stderr, "rotlab: %lld of the %lld lines before it could not be converted\n", failed, failed + converted);
      throw UsageError("line " + std::to_string(line_number) + " of the batch input '" + options.batch +
                       "' is longer than " + std::to_string(kMaxLineBytes) +
                       " bytes; a text form is one short line (is it a text file of rotations?)");
    }
    const std::string_view text = support::trim(line);  // also drops the \r of CRLF files
    if (text.empty() || text.front() == '#') continue;
    const std::size_t start = out.size();
    try {
      const InputRotation input = readRotationText(text, options.orthonormalize);
      JsonWriter json(out);
      json.beginObject().key("line").integer(line_number);
      writeRepresentations(json, input.rotation, selection, options.radians);
      if (input.orthonormalized) writeOrthonormalized(json, *input.orthonormalized);
      json.endObject();
      ++converted;
    } catch (const InputError& e) {
      out.resize(start);  // drop a half-written object
      JsonWriter json(out);
      json.beginObject().key("line").integer(line_number).key("error").string(e.what()).endObject();
      ++failed;
    }
    out += '\n';
    if (out.size() >= kFlushBytes) {
      writeStdout(out);
      out.clear();
    }
  }
  if (in->bad()) throw IoError("reading the batch input '" + options.batch + "' failed: " + std::strerror(errno));
  writeStdout(out);
  flushStdout();
  if (failed > 0) {
    std::fprintf(stderr, "rotlab: %lld of %lld lines could not be converted (see their \"error\" objects)\n", failed,
                 failed + converted);
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace rotlab::cli
