#pragma once
// Network links of the UML guest through rtnetlink (libmnl): the equivalent of
// `ip link add dev NAME type vcan up` and `ip link set up lo`, without starting iproute2 (a
// process start costs about 0.1 s in the guest).
#include <string>

namespace fopid::hil::sandbox {

// Creates a virtual CAN interface `name` (vcan.ko must be loaded) and brings it up in the same
// request. false with `error` (the kernel's reason) when the kernel refuses.
bool create_vcan_up(const std::string& name, std::string& error);

// Brings an existing interface up.
bool set_link_up(const std::string& name, std::string& error);

}  // namespace fopid::hil::sandbox
