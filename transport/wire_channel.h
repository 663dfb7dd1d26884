// Moving protocol lines over file descriptors (pipes or a socket), bounded in
// size and in time. LineBuffer splits a byte stream into lines of at most
// kMaxLineBytes; WireChannel is the harness side: non-blocking, it writes
// queued requests while reading replies, so a pipelined batch never
// deadlocks on full pipe buffers, and every wait has a deadline.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>

namespace lblcheck::wire {

using Clock = std::chrono::steady_clock;

class LineBuffer {
 public:
  enum class Next { kLine, kNeedMore, kTooLong };

  void append(const char* data, size_t size);
  // kLine: *line is the next line without its '\n' (valid until the next
  // call). kTooLong: a line exceeded kMaxLineBytes; its bytes are dropped up
  // to and including its '\n' (later calls resynchronise on the next line).
  Next next_line(std::string_view* line);
  // Bytes of an unfinished line (what a peer that stops mid-message sent).
  std::string_view partial() const;

 private:
  std::string buffer_;
  size_t start_ = 0;         // first unread byte
  size_t scanned_ = 0;       // bytes from start_ already searched for '\n'
  bool discarding_ = false;  // inside an overlong line: drop until '\n'
};

enum class ChannelEvent {
  kLine,       // a complete line
  kTimeout,    // deadline passed
  kClosed,     // peer closed the stream between messages
  kTruncated,  // peer closed the stream in the middle of a message
  kTooLong,    // a line longer than kMaxLineBytes
};

// Set (by the CLI's Ctrl-C flag): every wait for a peer ends within a tenth
// of a second as a timeout, so a hung estimator cannot hold an interrupted
// run for its whole deadline. The callers discard what was in flight.
void abandon_waits_when(const std::atomic<bool>* flag);

class WireChannel {
 public:
  // Does not own the descriptors; makes them non-blocking.
  WireChannel(int read_fd, int write_fd, bool is_socket);

  // A descriptor that becomes readable when the peer process ends (a pidfd):
  // the stream is then closed once what the peer wrote is read, even when a
  // process it forked still holds the other end open.
  void watch_exit(int exit_fd) { exit_fd_ = exit_fd; }

  // Seals the payload with its checksum and queues it for writing.
  void send(std::string_view payload);
  // Writes queued output while waiting for the next line, until the deadline.
  ChannelEvent next_line(Clock::time_point deadline, std::string_view* line);
  // Writes all queued output (best effort, until the deadline).
  void flush(Clock::time_point deadline);
  // The unfinished line after kTruncated.
  std::string_view partial() const { return lines_.partial(); }

 private:
  void write_some();
  void read_some();
  bool wait(Clock::time_point deadline);  // false on timeout

  int read_fd_;
  int write_fd_;
  bool is_socket_;
  int exit_fd_ = -1;
  LineBuffer lines_;
  std::string out_;
  size_t out_start_ = 0;
  bool read_closed_ = false;
  bool write_broken_ = false;  // peer stopped reading: keep reading what it already sent
};

}  // namespace lblcheck::wire
