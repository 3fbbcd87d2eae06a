fopid_add_gtest(test_atomic_file unit test_atomic_file.cpp LIBS fopid_hosted)
fopid_add_gtest(test_coeff_file unit test_coeff_file.cpp LIBS fopid_hosted)
fopid_add_gtest(test_coeff_file_writer unit test_coeff_file_writer.cpp LIBS fopid_hosted)
fopid_add_gtest(test_plant_json unit test_plant_json.cpp LIBS fopid_hosted)
# Integration with the emitter of `fopid-tune emit` (host/realize): the writer against the reader.
fopid_add_gtest(test_coeff_file_emitted unit test_coeff_file_emitted.cpp LIBS fopid_hosted fopid_realize)
fopid_add_gtest(test_socketcan unit test_socketcan.cpp LIBS fopid_hosted)
fopid_add_gtest(test_zoh unit test_zoh.cpp LIBS fopid_hosted)
fopid_add_gtest(test_step_metrics unit test_step_metrics.cpp LIBS fopid_hosted)
