fopid_add_gtest(test_fopid_vcan_sandbox sil test_fopid_vcan_sandbox.cpp
  LIBS fopid_hil_test_support fopid_hil_can)
add_dependencies(test_fopid_vcan_sandbox fopid-can-probe fopid-xsave-probe fopid-guest-init fopid-guest-initramfs)
