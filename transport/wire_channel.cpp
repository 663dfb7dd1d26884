#include "transport/wire_channel.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

#include "transport/wire_checksum.h"
#include "transport/wire_messages.h"

namespace lblcheck::wire {

void LineBuffer::append(const char* data, size_t size) {
  if (discarding_) {
    const char* newline = static_cast<const char*>(memchr(data, '\n', size));
    if (newline == nullptr) {
      return;
    }
    discarding_ = false;
    size -= static_cast<size_t>(newline + 1 - data);
    data = newline + 1;
  }
  // Compact before growing so the buffer stays about one window in size.
  if (start_ > 0 && start_ * 2 >= buffer_.size()) {
    buffer_.erase(0, start_);
    start_ = 0;
  }
  buffer_.append(data, size);
}

LineBuffer::Next LineBuffer::next_line(std::string_view* line) {
  const size_t available = buffer_.size() - start_;
  const char* begin = buffer_.data() + start_;
  const void* newline = memchr(begin + scanned_, '\n', available - scanned_);
  if (newline == nullptr) {
    scanned_ = available;
    if (available >= kMaxLineBytes) {
      // Drop what we have and the rest of the line when it arrives.
      buffer_.clear();
      start_ = scanned_ = 0;
      discarding_ = true;
      return Next::kTooLong;
    }
    return Next::kNeedMore;
  }
  const size_t length = static_cast<size_t>(static_cast<const char*>(newline) - begin);
  start_ += length + 1;
  scanned_ = 0;
  if (length + 1 > kMaxLineBytes) {
    return Next::kTooLong;
  }
  *line = std::string_view(begin, length);
  return Next::kLine;
}

std::string_view LineBuffer::partial() const {
  return std::string_view(buffer_).substr(start_);
}

WireChannel::WireChannel(int read_fd, int write_fd, bool is_socket)
    : read_fd_(read_fd), write_fd_(write_fd), is_socket_(is_socket) {
  for (int fd : {read_fd, write_fd}) {
    fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  }
}

void WireChannel::send(std::string_view payload) {
  if (out_start_ == out_.size()) {
    out_.clear();
    out_start_ = 0;
  }
  append_sealed_line(out_, payload);
}

void WireChannel::write_some() {
  while (out_start_ < out_.size() && !write_broken_) {
    const char* data = out_.data() + out_start_;
    const size_t size = out_.size() - out_start_;
    // MSG_NOSIGNAL: a vanished peer is an EPIPE status, never a SIGPIPE.
    const ssize_t n =
        is_socket_ ? ::send(write_fd_, data, size, MSG_NOSIGNAL) : ::write(write_fd_, data, size);
    if (n > 0) {
      out_start_ += static_cast<size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      return;
    } else {
      // EPIPE / ECONNRESET: the peer is gone; what it already wrote is still
      // readable, so the caller learns which requests it answered.
      write_broken_ = true;
      out_.clear();
      out_start_ = 0;
    }
  }
}

void WireChannel::read_some() {
  char chunk[16384];
  for (;;) {
    const ssize_t n = ::read(read_fd_, chunk, sizeof chunk);
    if (n > 0) {
      lines_.append(chunk, static_cast<size_t>(n));
      if (static_cast<size_t>(n) < sizeof chunk) {
        return;
      }
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      return;
    } else {
      read_closed_ = true;  // EOF, ECONNRESET, or any read error: no more data
      return;
    }
  }
}

namespace {
std::atomic<const std::atomic<bool>*> g_abandon{nullptr};
constexpr int kAbandonCheck_ms = 100;

bool abandoned() {
  const std::atomic<bool>* flag = g_abandon.load();
  return flag != nullptr && flag->load();
}
}  // namespace

void abandon_waits_when(const std::atomic<bool>* flag) {
  g_abandon.store(flag);
}

bool WireChannel::wait(Clock::time_point deadline) {
  const bool want_write = out_start_ < out_.size() && !write_broken_;
  pollfd fds[3];
  nfds_t count = 0;
  fds[count++] = {read_fd_, POLLIN, 0};
  if (want_write) {
    if (write_fd_ == read_fd_) {
      fds[0].events |= POLLOUT;
    } else {
      fds[count++] = {write_fd_, POLLOUT, 0};
    }
  }
  const nfds_t exit_index = count;
  if (exit_fd_ >= 0) {
    fds[count++] = {exit_fd_, POLLIN, 0};
  }
  for (;;) {
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero() || abandoned()) {
      return false;
    }
    // Round up so that we never spin with a zero timeout before the deadline.
    const auto left_ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
    const int slice_ms = g_abandon.load() != nullptr ? kAbandonCheck_ms : 60000;
    const int rc = ::poll(fds, count, static_cast<int>(std::min<int64_t>(left_ms, slice_ms)));
    if (rc > 0) {
      break;
    }
    if (rc < 0 && errno != EINTR) {
      return false;
    }
  }
  for (nfds_t i = 0; i < exit_index; ++i) {
    if (fds[i].revents & POLLOUT) {
      write_some();
    }
    if (fds[i].fd == write_fd_ && fds[i].fd != read_fd_ && (fds[i].revents & (POLLERR | POLLHUP))) {
      write_some();  // reports EPIPE and marks the write side broken
    }
  }
  if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
    read_some();
  }
  if (exit_fd_ >= 0 && (fds[exit_index].revents & (POLLIN | POLLHUP | POLLERR))) {
    // The peer is gone: what it wrote is all there will be.
    read_some();
    read_closed_ = true;
  }
  return true;
}

ChannelEvent WireChannel::next_line(Clock::time_point deadline, std::string_view* line) {
  write_some();
  for (;;) {
    switch (lines_.next_line(line)) {
      case LineBuffer::Next::kLine:
        return ChannelEvent::kLine;
      case LineBuffer::Next::kTooLong:
        return ChannelEvent::kTooLong;
      case LineBuffer::Next::kNeedMore:
        break;
    }
    if (read_closed_) {
      return lines_.partial().empty() ? ChannelEvent::kClosed : ChannelEvent::kTruncated;
    }
    if (!wait(deadline)) {
      return ChannelEvent::kTimeout;
    }
  }
}

void WireChannel::flush(Clock::time_point deadline) {
  write_some();
  while (out_start_ < out_.size() && !write_broken_ && !read_closed_) {
    if (!wait(deadline)) {
      return;
    }
  }
}

}  // namespace lblcheck::wire
