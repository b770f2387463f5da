// rotlab convert --batch FILE: one text-form rotation per line in, one JSON line per line out.
//
// Streams: a line is read into one reused string and its JSON appended to one reused output
// buffer, flushed in 64 KiB blocks, so 10^5 lines take about as long as their conversions.
#include "cli.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>

namespace rotlab::cli {

int runBatch(const ConvertOptions& options) {
  const Selection selection = parseSelection(options.to, Selection::everything());
  std::ifstream file;
  std::istream* in = &std::cin;
  if (options.batch != "-") {
    file.open(options.batch);
    if (!file) throw UsageError("cannot open the batch file '" + options.batch + "': " + std::strerror(errno));
    in = &file;
  } else {
    std::ios::sync_with_stdio(false);  // stdin is read only through std::cin from here on
  }

  std::string line;
  std::string out;
  constexpr std::size_t kFlushBytes = 1 << 16;
  out.reserve(2 * kFlushBytes);
  long long line_number = 0;
  long long converted = 0;
  long long failed = 0;
  while (std::getline(*in, line)) {
    ++line_number;
    const std::string_view text = trim(line);  // also drops the \r of CRLF files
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
  if (in->bad()) throw UsageError("reading the batch input '" + options.batch + "' failed: " + std::strerror(errno));
  writeStdout(out);
  std::fflush(stdout);
  if (failed > 0) {
    std::fprintf(stderr, "rotlab: %lld of %lld lines could not be converted (see their \"error\" objects)\n", failed,
                 failed + converted);
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace rotlab::cli
