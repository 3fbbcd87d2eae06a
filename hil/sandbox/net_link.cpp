#include "hil/sandbox/net_link.hpp"

#include <libmnl/libmnl.h>
#include <net/if.h>
// After <net/if.h>: <linux/if.h> would redefine its flags and structs.
#include <linux/if_link.h>
#include <linux/rtnetlink.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <vector>

namespace fopid::hil::sandbox {

namespace {

// Sends one RTM_NEWLINK request and waits for the kernel's acknowledgement.
bool transact(nlmsghdr* nlh, unsigned seq, const std::string& what, std::string& error) {
  mnl_socket* nl = mnl_socket_open(NETLINK_ROUTE);
  if (nl == nullptr) {
    error = what + ": cannot open a netlink socket: " + std::strerror(errno);
    return false;
  }
  bool ok = false;
  if (mnl_socket_bind(nl, 0, MNL_SOCKET_AUTOPID) < 0) {
    error = what + ": cannot bind the netlink socket: " + std::strerror(errno);
  } else if (mnl_socket_sendto(nl, nlh, nlh->nlmsg_len) < 0) {
    error = what + ": netlink send failed: " + std::strerror(errno);
  } else {
    std::vector<char> buf(static_cast<std::size_t>(MNL_SOCKET_BUFFER_SIZE));
    const ssize_t n = mnl_socket_recvfrom(nl, buf.data(), buf.size());
    if (n < 0) {
      error = what + ": no netlink answer: " + std::strerror(errno);
    } else if (mnl_cb_run(buf.data(), static_cast<size_t>(n), seq, mnl_socket_get_portid(nl), nullptr, nullptr) < 0) {
      // mnl_cb_run turns the kernel's error acknowledgement into errno.
      error = what + " failed: " + std::strerror(errno);
    } else {
      ok = true;
    }
  }
  mnl_socket_close(nl);
  return ok;
}

struct Request {
  std::vector<char> buf = std::vector<char>(static_cast<std::size_t>(MNL_SOCKET_BUFFER_SIZE));
  nlmsghdr* nlh = nullptr;
  unsigned seq = 0;

  explicit Request(std::uint16_t flags) {
    nlh = mnl_nlmsg_put_header(buf.data());
    nlh->nlmsg_type = RTM_NEWLINK;
    nlh->nlmsg_flags = static_cast<std::uint16_t>(NLM_F_REQUEST | NLM_F_ACK | flags);
    seq = static_cast<unsigned>(std::time(nullptr));
    nlh->nlmsg_seq = seq;
  }
  ifinfomsg* link(int index) {
    auto* ifm = static_cast<ifinfomsg*>(mnl_nlmsg_put_extra_header(nlh, sizeof(ifinfomsg)));
    ifm->ifi_family = AF_UNSPEC;
    ifm->ifi_index = index;
    ifm->ifi_flags = IFF_UP;
    ifm->ifi_change = IFF_UP;
    return ifm;
  }
};

}  // namespace

bool create_vcan_up(const std::string& name, std::string& error) {
  if (name.empty() || name.size() >= IFNAMSIZ) {
    error = "interface name '" + name + "' is empty or longer than 15 characters";
    return false;
  }
  Request r(NLM_F_CREATE | NLM_F_EXCL);
  r.link(0);
  mnl_attr_put_strz(r.nlh, IFLA_IFNAME, name.c_str());
  nlattr* info = mnl_attr_nest_start(r.nlh, IFLA_LINKINFO);
  mnl_attr_put_strz(r.nlh, IFLA_INFO_KIND, "vcan");
  mnl_attr_nest_end(r.nlh, info);
  return transact(r.nlh, r.seq, "creating vcan interface " + name, error);
}

bool set_link_up(const std::string& name, std::string& error) {
  const unsigned index = if_nametoindex(name.c_str());
  if (index == 0) {
    error = "interface " + name + " does not exist";
    return false;
  }
  Request r(0);
  r.link(static_cast<int>(index));
  return transact(r.nlh, r.seq, "bringing up " + name, error);
}

}  // namespace fopid::hil::sandbox
