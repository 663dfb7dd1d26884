// HOST:PORT as every TCP option reads it, and listening on a name or an
// IPv6 address: a connection made to what was parsed arrives.
#include <gtest/gtest.h>

#include <string>

#include "core/errors.h"
#include "transport/host_port.h"
#include "transport/tcp_client.h"

namespace lblcheck::wire {
namespace {

HostPort parsed(const std::string& text, bool allow_zero = true) {
  std::string why;
  const auto at = parse_host_port(text, allow_zero, &why);
  EXPECT_TRUE(at.has_value()) << text << ": " << why;
  return at.value_or(HostPort{});
}

std::string refused(const std::string& text, bool allow_zero = true) {
  std::string why;
  EXPECT_FALSE(parse_host_port(text, allow_zero, &why).has_value()) << text;
  return why;
}

TEST(HostPort, NamesIpv4AndBracketedIpv6) {
  EXPECT_EQ(parsed("localhost:5555").host, "localhost");
  EXPECT_EQ(parsed("localhost:5555").port, 5555);
  EXPECT_EQ(parsed("127.0.0.1:0").port, 0);
  EXPECT_EQ(parsed("[::1]:5555").host, "::1");
  EXPECT_EQ(parsed("[fe80::1%lo]:7").host, "fe80::1%lo");
  EXPECT_EQ(host_port_text("::1", 5555), "[::1]:5555");
  EXPECT_EQ(host_port_text("localhost", 5), "localhost:5");
}

TEST(HostPort, WhatIsNotHostPortSaysWhy) {
  EXPECT_NE(refused("localhost").find("no port"), std::string::npos);
  EXPECT_NE(refused(":5555").find("no host"), std::string::npos);
  EXPECT_NE(refused("::1:5555").find("brackets"), std::string::npos);
  EXPECT_NE(refused("localhost:65536").find("0..65535"), std::string::npos);
  EXPECT_NE(refused("localhost:0x10").find("0..65535"), std::string::npos);
  EXPECT_NE(refused("localhost:0", false).find("1..65535"), std::string::npos);
  EXPECT_NE(refused("localhost:").find("got ''"), std::string::npos);
}

// Listening on `host` (port 0), then connecting to what it bound.
void expect_connects(const std::string& host) {
  TcpAcceptor acceptor(host, 0);
  ASSERT_GT(acceptor.port(), 0);
  const auto client = connect_tcp(host, acceptor.port(), 2.0);
  const auto served = acceptor.accept_link(2.0);
  ASSERT_NE(client, nullptr);
  ASSERT_NE(served, nullptr);
  // The peer is named by its numeric address ("localhost" may resolve to
  // either loopback first).
  const std::string peer = served->closed_reason();
  EXPECT_TRUE(peer.find("[::1]:") != std::string::npos ||
              (host != "::1" && peer.find("127.0.0.1:") != std::string::npos))
      << peer;
}

TEST(TcpAcceptor, ListensOnAHostName) {
  expect_connects("localhost");
}

TEST(TcpAcceptor, ListensOnIpv6) {
  try {
    TcpAcceptor probe("::1", 0);
  } catch (const SetupError& e) {
    GTEST_SKIP() << "no IPv6 loopback on this machine: " << e.what();
  }
  expect_connects("::1");
}

TEST(TcpAcceptor, AnUnknownHostIsASetupErrorNamingIt) {
  try {
    TcpAcceptor acceptor("no-such-host.invalid", 0);
    FAIL() << "listened on an unknown host";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-host.invalid"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lblcheck::wire
