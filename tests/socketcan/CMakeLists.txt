# The hardware path on the real Linux CAN stack (issue 17 item 4): tst_socketcanvm runs inside
# a QEMU VM with a kernel vcan0 (scripts/socketcan-vm/run-in-vm.sh, docs/hardware.md, "The
# hardware path on a real kernel"). CTest skips it (exit 77) where QEMU, the kernel or busybox
# is missing.
add_executable(tst_socketcanvm tst_socketcanvm.cpp RecordChecks.cpp TrialChecks.cpp SocketCanVmTest.h
               VmPrograms.h CandumpRates.h)
target_link_libraries(tst_socketcanvm PRIVATE Qt6::Test sare_build_flags sare_storage sare_control)
target_include_directories(tst_socketcanvm PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tst_socketcanvm PRIVATE SARE_CLI_PATH="$<TARGET_FILE:sare>")
add_dependencies(tst_socketcanvm sare)
if(SARE_BUILD_GUI)
  target_compile_definitions(tst_socketcanvm PRIVATE SARE_STUDIO_PATH="$<TARGET_FILE:sare-studio>")
  add_dependencies(tst_socketcanvm sare-studio)
endif()

# The VM's timeout is below CTest's so that a hung guest is reported by run-in-vm.sh (and the VM
# stopped) rather than killed from outside. The test takes 1.5 to 2.5 minutes (the trial of
# check e 40 s of them); 400 s leave room for a loaded machine and for checks c and e each run
# twice. RUN_SERIAL: the guest's two CPUs are emulated on the host's cores, and the frame-rate checks
# judge what the guest managed to send; a test beside it would take those cores (and be slowed by
# it). The guest's output stays in socketcan_vm-out.
add_test(NAME socketcan_vm
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/socketcan-vm/run-in-vm.sh --timeout 400
                 --keep ${CMAKE_CURRENT_BINARY_DIR}/socketcan_vm-out $<TARGET_FILE:tst_socketcanvm>)
set_tests_properties(socketcan_vm PROPERTIES LABELS socketcan TIMEOUT 430 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
