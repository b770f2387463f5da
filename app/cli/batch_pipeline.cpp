#include "batch_pipeline.hpp"

#include <rotlab/error.hpp>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <unistd.h>

namespace rotlab::cli {
namespace {

constexpr std::size_t kReadBytes = std::size_t{1} << 16;
constexpr std::size_t kMaxChunkInputBytes = std::size_t{1} << 18;
// The most the reader holds: a chunk's input, one line too long to end and one read more.
constexpr std::size_t kInputBufferBytes = kMaxChunkInputBytes + kMaxLineBytes + 2 * kReadBytes;
constexpr std::size_t kTargetChunkOutputBytes = std::size_t{1} << 20;
// Until this much output is written, chunks aim at a sixteenth of the target: a short run is cut
// into enough chunks to keep every worker busy to its end, and touches fewer new pages of
// memory (a first touch costs ~14 us on the project's virtual machine).
constexpr std::size_t kShortRunOutputBytes = std::size_t{8} << 20;
constexpr std::size_t kFirstChunkLines = 256;
constexpr std::size_t kMinChunkLines = 16;
constexpr std::size_t kMaxChunkLines = std::size_t{1} << 14;
constexpr unsigned kChunksPerThread = 2;

// Cuts the input into chunks of whole lines. Holds at most one chunk's bytes, one read and
// one line ahead: a line is never read further than kMaxLineBytes + 1 bytes without a '\n'.
class ChunkReader {
 public:
  explicit ChunkReader(const PipelineOptions& options) : options_(options) { pending_.reserve(kInputBufferBytes); }

  bool finished() const { return finished_; }
  int readErrno() const { return read_errno_; }

  // The next chunk of at most `max_lines` lines into chunk.input; false at the end.
  bool next(BatchChunk& chunk, std::size_t max_lines) {
    if (finished_) return false;
    std::size_t cut = 0;  // bytes of pending_ that go into the chunk
    for (;;) {
      while (lines_ < max_lines) {  // count the lines read so far, up to max_lines
        const void* newline = std::memchr(pending_.data() + scanned_, '\n', pending_.size() - scanned_);
        if (newline == nullptr) {
          scanned_ = pending_.size();
          break;
        }
        scanned_ = static_cast<std::size_t>(static_cast<const char*>(newline) - pending_.data()) + 1;
        line_end_ = scanned_;
        ++lines_;
      }
      if (lines_ >= max_lines || (pending_.size() >= kMaxChunkInputBytes && line_end_ > 0)) {
        cut = line_end_;
        break;
      }
      if (pending_.size() - line_end_ > kMaxLineBytes) {  // a line too long: the converter says so
        cut = pending_.size();
        finished_ = true;
        break;
      }
      if (!readMore()) {  // the end (or a read error): the rest, a last line without '\n'
        cut = pending_.size();
        finished_ = true;
        break;
      }
    }
    // The chunk takes pending_'s buffer with the lines (no copy of them), and pending_ keeps the
    // bytes after the cut, in the chunk's previous buffer.
    chunk.input.swap(pending_);
    pending_.assign(chunk.input, cut);
    chunk.input.resize(cut);
    chunk.first_line = next_line_;
    // The whole lines found above end at line_end_; a cut elsewhere (the end, a line too long)
    // adds no '\n' after it, as the scan has reached the end of pending_ then.
    chunk.newlines = lines_;
    next_line_ += static_cast<long long>(lines_);
    scanned_ = 0;
    line_end_ = 0;
    lines_ = 0;
    return !chunk.input.empty();
  }

 private:
  bool readMore() {
    const std::size_t old_size = pending_.size();
    pending_.resize(old_size + kReadBytes);
    ssize_t got = 0;
    do {
      got = ::read(options_.fd, pending_.data() + old_size, kReadBytes);
    } while (got < 0 && errno == EINTR);
    if (got < 0) read_errno_ = errno;
    pending_.resize(old_size + static_cast<std::size_t>(std::max<ssize_t>(got, 0)));
    return got > 0;
  }

  const PipelineOptions& options_;
  std::string pending_;
  std::size_t scanned_ = 0;   // bytes of pending_ searched for '\n'
  std::size_t line_end_ = 0;  // the end of the last whole line found (after its '\n')
  std::size_t lines_ = 0;     // whole lines found
  long long next_line_ = 1;
  bool finished_ = false;
  int read_errno_ = 0;
};

// Worker threads converting submitted chunks; the destructor stops and joins them.
class Workers {
 public:
  Workers(unsigned count, const std::function<void(BatchChunk&)>& convert) : convert_(convert) {
    threads_.reserve(count);
    for (unsigned i = 0; i < count; ++i) threads_.emplace_back([this] { work(); });
  }
  ~Workers() {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    work_ready_.notify_all();
    for (auto& thread : threads_) thread.join();
  }
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;

  void submit(BatchChunk& chunk) {
    {
      const std::lock_guard lock(mutex_);
      chunk.done = false;
      queue_.push_back(&chunk);
    }
    work_ready_.notify_one();
  }
  void waitFor(const BatchChunk& chunk) {
    std::unique_lock lock(mutex_);
    chunk_done_.wait(lock, [&] { return chunk.done; });
  }

 private:
  void work() {
    for (;;) {
      BatchChunk* chunk = nullptr;
      {
        std::unique_lock lock(mutex_);
        work_ready_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
        if (stopping_) return;
        chunk = queue_.front();
        queue_.pop_front();
      }
      convertCatching(convert_, *chunk);
      {
        const std::lock_guard lock(mutex_);
        chunk->done = true;
      }
      chunk_done_.notify_all();
    }
  }

 public:
  static void convertCatching(const std::function<void(BatchChunk&)>& convert, BatchChunk& chunk) {
    try {
      convert(chunk);
    } catch (...) {
      chunk.problem = std::current_exception();
    }
  }

 private:
  const std::function<void(BatchChunk&)>& convert_;
  std::mutex mutex_;
  std::condition_variable work_ready_, chunk_done_;
  std::deque<BatchChunk*> queue_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace

void BatchChunk::clearResults() {
  output.clear();
  converted = failed = too_long_line = 0;
  problem = nullptr;
  done = false;
}

void forEachLine(BatchChunk& chunk, const std::function<void(std::string_view, long long)>& line) {
  const std::string_view input = chunk.input;
  long long line_number = chunk.first_line;
  for (std::size_t start = 0; start < input.size(); ++line_number) {
    const std::size_t newline = input.find('\n', start);
    const std::size_t end = newline == std::string_view::npos ? input.size() : newline;
    if (end - start > kMaxLineBytes) {
      chunk.too_long_line = line_number;
      return;
    }
    line(input.substr(start, end - start), line_number);
    start = end + 1;
  }
}

unsigned defaultWorkerThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

void runPipeline(const PipelineOptions& options, const std::function<void(BatchChunk&)>& convert,
                 const std::function<void(const BatchChunk&)>& write) {
  const unsigned threads = std::max(1u, options.worker_threads);
  const std::size_t max_in_flight = threads == 1 ? 1 : kChunksPerThread * threads;
  // The chunks outlive the workers, which point at them.
  std::vector<std::unique_ptr<BatchChunk>> chunks;
  for (std::size_t i = 0; i < max_in_flight; ++i) {
    chunks.push_back(std::make_unique<BatchChunk>());
    // Allocated once (pages are touched only as written): the buffers are reused, and the
    // input buffers change hands with the reader's.
    chunks.back()->input.reserve(kInputBufferBytes);
    chunks.back()->output.reserve(2 * kTargetChunkOutputBytes);
  }
  std::unique_ptr<Workers> workers;
  if (threads > 1) workers = std::make_unique<Workers>(threads, convert);

  ChunkReader reader(options);
  std::deque<BatchChunk*> in_flight;  // in input order
  std::vector<BatchChunk*> idle;
  for (auto& chunk : chunks) idle.push_back(chunk.get());
  std::size_t lines_written = 0, bytes_written = 0;
  for (;;) {
    while (!idle.empty() && !reader.finished()) {
      const std::size_t lines =
          lines_written == 0 ? kFirstChunkLines
                             : std::clamp((bytes_written < kShortRunOutputBytes ? kTargetChunkOutputBytes / 16 : kTargetChunkOutputBytes) *
                                              lines_written / std::max<std::size_t>(bytes_written, 1),
                                          kMinChunkLines, kMaxChunkLines);
      BatchChunk& chunk = *idle.back();
      if (!reader.next(chunk, lines)) break;
      idle.pop_back();
      chunk.clearResults();
      in_flight.push_back(&chunk);
      if (workers) {
        workers->submit(chunk);
      } else {
        Workers::convertCatching(convert, chunk);
        chunk.done = true;
      }
    }
    if (in_flight.empty()) break;
    BatchChunk& chunk = *in_flight.front();
    in_flight.pop_front();
    if (workers) workers->waitFor(chunk);
    if (chunk.problem) std::rethrow_exception(chunk.problem);
    write(chunk);
    if (chunk.too_long_line != 0) return;
    lines_written += chunk.newlines + 1;
    bytes_written += chunk.output.size();
    idle.push_back(&chunk);
  }
  if (reader.readErrno() != 0) {
    throw IoError("reading the batch input '" + options.input_name + "' failed: " + std::strerror(reader.readErrno()));
  }
}

}  // namespace rotlab::cli
