// rotlab convert --batch FILE: one text-form rotation per line in, one JSON line per line out.
//
// Streams (batch_pipeline.hpp): chunks of lines are parsed, converted and formatted on worker
// threads (--threads, default one per core) and written in input order, one write per chunk,
// so the output is the same for any number of threads. A line is at most kMaxLineBytes long
// (a CRLF line's \r included): a text form is one short line (a matrix at full precision is
// ~250 bytes), and without a cap `--batch /dev/zero` or a binary file would be read into
// memory until the machine runs out of it.
#include "batch_pipeline.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "output.hpp"

#include <rotlab/support/text.hpp>
#include <rotlab/text_form.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

#include <fcntl.h>
#include <unistd.h>

namespace rotlab::cli {
namespace {

// One input line's JSON object (or nothing for a blank line or a comment), appended to the
// chunk's output.
void convertLine(BatchChunk& chunk, std::string_view line, long long line_number, const Selection& selection,
                 const ConvertOptions& options) {
  const std::string_view text = support::trim(line);  // also drops the \r of CRLF files
  if (text.empty() || text.front() == '#') return;
  std::string& out = chunk.output;
  const std::size_t start = out.size();
  try {
    ParseOptions parse;
    parse.orthonormalize = options.orthonormalize;
    const ParsedRotation input = parseRotation(text, parse);
    JsonWriter json(out, chunk.number_texts);
    json.beginObject().key("line").integer(line_number);
    writeRepresentations(json, input.rotation, selection, options.radians);
    if (input.orthonormalized) writeOrthonormalized(json, *input.orthonormalized);
    json.endObject();
    ++chunk.converted;
  } catch (const InputError& e) {
    out.resize(start);  // drop a half-written object
    JsonWriter json(out);
    json.beginObject().key("line").integer(line_number).key("error").string(e.what()).endObject();
    ++chunk.failed;
  }
  out += '\n';
}

// The open input: stdin for "-", else the file (closed by the destructor).
class BatchInput {
 public:
  explicit BatchInput(const std::string& name) {
    if (name == "-") return;
    do {
      fd_ = ::open(name.c_str(), O_RDONLY | O_CLOEXEC);
    } while (fd_ < 0 && errno == EINTR);
    if (fd_ < 0) throw IoError("cannot open the batch file '" + name + "': " + std::strerror(errno));
  }
  ~BatchInput() {
    if (fd_ != STDIN_FILENO) ::close(fd_);
  }
  BatchInput(const BatchInput&) = delete;
  BatchInput& operator=(const BatchInput&) = delete;
  int fd() const { return fd_; }

 private:
  int fd_ = STDIN_FILENO;
};

}  // namespace

int runBatch(const ConvertOptions& options) {
  const Selection selection = parseConvertSelection(options);
  const BatchInput input(options.batch);
  PipelineOptions pipeline;
  pipeline.fd = input.fd();
  pipeline.input_name = options.batch;
  pipeline.worker_threads = options.threads > 0 ? static_cast<unsigned>(options.threads) : defaultWorkerThreads();

  long long converted = 0;
  long long failed = 0;
  const auto convert = [&](BatchChunk& chunk) {
    forEachLine(chunk, [&](std::string_view line, long long line_number) {
      convertLine(chunk, line, line_number, selection, options);
    });
  };
  const auto write = [&](const BatchChunk& chunk) {
    writeStdout(chunk.output);
    converted += chunk.converted;
    failed += chunk.failed;
    if (chunk.too_long_line == 0) return;
    flushStdout();  // the lines before it are converted
    if (failed > 0) std::fprintf(stderr, "rotlab: %lld of the %lld lines before it could not be converted\n", failed, failed + converted);
    throw UsageError("line " + std::to_string(chunk.too_long_line) + " of the batch input '" + options.batch +
                     "' is longer than " + std::to_string(kMaxLineBytes) +
                     " bytes; a text form is one short line (is it a text file of rotations?)");
  };
  runPipeline(pipeline, convert, write);
  flushStdout();
  if (failed > 0) {
    std::fprintf(stderr, "rotlab: %lld of %lld lines could not be converted (see their \"error\" objects)\n", failed,
                 failed + converted);
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace rotlab::cli
