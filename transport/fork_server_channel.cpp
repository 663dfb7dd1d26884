#include <errno.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>

#include "transport/internal/fork_server_protocol.h"

namespace lblcheck::fork_server {

bool send_message(int socket_fd, const Message& message, const std::vector<int>& fds) {
  Message copy = message;
  iovec data{&copy, sizeof copy};
  msghdr header{};
  header.msg_iov = &data;
  header.msg_iovlen = 1;
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int) * kMaxPassedFds)] = {};
  if (!fds.empty()) {
    if (fds.size() > static_cast<size_t>(kMaxPassedFds)) {
      errno = EINVAL;
      return false;
    }
    header.msg_control = control;
    header.msg_controllen = CMSG_SPACE(sizeof(int) * fds.size());
    cmsghdr* rights = CMSG_FIRSTHDR(&header);
    rights->cmsg_level = SOL_SOCKET;
    rights->cmsg_type = SCM_RIGHTS;
    rights->cmsg_len = CMSG_LEN(sizeof(int) * fds.size());
    std::memcpy(CMSG_DATA(rights), fds.data(), sizeof(int) * fds.size());
  }
  for (;;) {
    const ssize_t sent = ::sendmsg(socket_fd, &header, MSG_NOSIGNAL);
    if (sent == static_cast<ssize_t>(sizeof copy)) {
      return true;
    }
    if (sent < 0 && errno == EINTR) {
      continue;
    }
    return false;
  }
}

int receive_message(int socket_fd, Message* message, std::vector<int>* fds, bool dont_wait) {
  fds->clear();
  iovec data{message, sizeof *message};
  msghdr header{};
  header.msg_iov = &data;
  header.msg_iovlen = 1;
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int) * kMaxPassedFds)];
  header.msg_control = control;
  header.msg_controllen = sizeof control;
  ssize_t got = 0;
  do {
    got = ::recvmsg(socket_fd, &header, MSG_CMSG_CLOEXEC | (dont_wait ? MSG_DONTWAIT : 0));
  } while (got < 0 && errno == EINTR);
  if (got <= 0) {
    return static_cast<int>(got);
  }
  for (cmsghdr* c = CMSG_FIRSTHDR(&header); c != nullptr; c = CMSG_NXTHDR(&header, c)) {
    if (c->cmsg_level != SOL_SOCKET || c->cmsg_type != SCM_RIGHTS) {
      continue;
    }
    const size_t count = (c->cmsg_len - CMSG_LEN(0)) / sizeof(int);
    for (size_t i = 0; i < count; ++i) {
      int fd = -1;
      std::memcpy(&fd, CMSG_DATA(c) + i * sizeof(int), sizeof fd);
      fds->push_back(fd);
    }
  }
  if (got != static_cast<ssize_t>(sizeof *message) ||
      (header.msg_flags & (MSG_TRUNC | MSG_CTRUNC)) != 0) {
    for (const int fd : *fds) {
      ::close(fd);
    }
    fds->clear();
    errno = EBADMSG;
    return -1;
  }
  return 1;
}

}  // namespace lblcheck::fork_server
