#pragma once
// The streaming pipeline of `convert --batch`: the input is read in chunks of whole lines, the
// chunks are converted on worker threads, and each chunk's output is handed on in input order.
//
// Memory stays bounded whatever the input's size: at most kChunksPerThread chunks per worker
// are in flight, a chunk holds at most kMaxChunkInputBytes of input (plus one line), and the
// number of lines per chunk follows the output per line measured so far, so that a chunk's
// output is about kTargetChunkOutputBytes (a sixteenth of it for the first few MB, so that a
// short run still has enough chunks for every worker).

#include <rotlab/support/shortest_double.hpp>

#include <cstddef>
#include <exception>
#include <functional>
#include <string>
#include <string_view>

namespace rotlab::cli {

/// The longest line, in bytes without its '\n' (a CRLF line's '\r' included).
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 16;

/// Whole lines of the input and, once converted, their output.
struct BatchChunk {
  std::string input;        // whole lines, each ending in '\n' but perhaps the input's last
  long long first_line = 1;  // the 1-based line number of the first line of `input`
  std::size_t newlines = 0;  // '\n' in `input`
  std::string output;
  support::ShortestCharsCache number_texts;  // the converter's, for the numbers it writes
  long long converted = 0;
  long long failed = 0;
  /// Set by the converter when a line is longer than kMaxLineBytes: that line's number. The
  /// chunk's output and counts cover the lines before it, and the run ends after this chunk.
  long long too_long_line = 0;
  std::exception_ptr problem;  // an unexpected exception of the converter, rethrown in order
  bool done = false;           // converted (guarded by the pipeline's mutex)

  void clearResults();
};

/// Calls `line(text, line_number)` for each line of `chunk.input` (without its '\n'), in
/// order, stopping at a line longer than kMaxLineBytes (recorded in chunk.too_long_line).
void forEachLine(BatchChunk& chunk, const std::function<void(std::string_view, long long)>& line);

struct PipelineOptions {
  int fd = 0;                   // the open input, read with read(2) until its end
  std::string input_name;       // for messages: "reading the batch input '<name>' failed: ..."
  unsigned worker_threads = 1;  // 1: every chunk is converted on the calling thread
};

/// Reads `options.fd` to its end, converts every chunk with `convert` (on worker threads,
/// concurrently: it must only touch its chunk) and calls `write` with each converted chunk in
/// input order on the calling thread. Ends after a chunk with too_long_line set. Rethrows an
/// exception of `convert` (when its chunk's turn comes) or of `write`; throws IoError when
/// reading fails (after writing the chunks read before).
void runPipeline(const PipelineOptions& options, const std::function<void(BatchChunk&)>& convert,
                 const std::function<void(const BatchChunk&)>& write);

/// The default number of worker threads: the machine's cores (at least 1).
unsigned defaultWorkerThreads();

}  // namespace rotlab::cli
