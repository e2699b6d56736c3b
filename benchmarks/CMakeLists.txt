# Speed is measured by `sare bench emg|import|control`; this folder holds
# scripts that run those commands and cross-check against other tools.

# End to end, side by side: `sare emg summary` against pandas.read_csv +
# scipy.signal.sosfiltfilt on the same 2-channel 10 kHz 2-minute CSV, same
# answers checked (see the script's header). A target, not a test: speed is
# measured, never asserted in ctest. The SciPy side needs python3-scipy and
# python3-pandas; without them only sare's time is printed.
#   cmake --build build/release --target bench_emg_summary_vs_scipy
# /usr/bin first: Debian's interpreter is the one apt's python3-scipy and
# python3-pandas install into (a pyenv or venv python3 earlier on PATH may lack
# them). Override with -DSARE_BENCH_PYTHON=/path/to/python3.
find_program(SARE_BENCH_PYTHON NAMES python3 HINTS /usr/bin)
if(SARE_BENCH_PYTHON)
  add_custom_target(bench_emg_summary_vs_scipy
    COMMAND ${SARE_BENCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/emg_summary_vs_scipy.py
            --sare $<TARGET_FILE:sare> --workdir ${CMAKE_CURRENT_BINARY_DIR}
    DEPENDS sare
    USES_TERMINAL
    COMMENT "sare emg summary vs pandas + SciPy, end to end")
endif()

# A batch, side by side: `sare emg summary --input DIR --jobs CORES` against the
# same pandas + SciPy pipeline over 20 two-channel 10 kHz 2-minute recordings,
# in CSV and in EDF, run one file after another and over every core with
# concurrent.futures (see the script's header). Needs numpy, python3-scipy and
# python3-pandas; a target, never a ctest.
#   cmake --build build/release --target bench_emg_batch_vs_scipy
if(SARE_BENCH_PYTHON)
  add_custom_target(bench_emg_batch_vs_scipy
    COMMAND ${SARE_BENCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/emg_batch_vs_scipy.py
            --sare $<TARGET_FILE:sare> --workdir ${CMAKE_CURRENT_BINARY_DIR}
    DEPENDS sare
    USES_TERMINAL
    COMMENT "sare emg summary on a batch vs pandas + SciPy, one process and a process pool")
endif()

# sare db push throughput (docs/multisite.md): N finished sessions with their recordings pushed
# to a study on a private PostgreSQL 15 server the script starts, and to a study file.
#   cmake --build build/release --target bench_push_throughput
add_custom_target(bench_push_throughput
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/push_throughput.sh --sare $<TARGET_FILE:sare>
  DEPENDS sare
  USES_TERMINAL
  COMMENT "sare db push: sessions per second with their recordings")

# What MDF and MNF cost `sare emg summary` (issue 24, part 4: at most 30 %): a
# 10-minute 2-channel 10 kHz recording as CSV and EDF, the summary with and
# without --no-spectral interleaved, and scipy.signal.welch over the same
# channels and lifts in one process, same MDF/MNF checked to 1e-9 (see the
# script's header). Needs numpy, python3-scipy and python3-pandas; a target, never a ctest.
#   cmake --build build/release --target bench_emg_fatigue_cost
if(SARE_BENCH_PYTHON)
  add_custom_target(bench_emg_fatigue_cost
    COMMAND ${SARE_BENCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/emg_fatigue_cost.py
            --sare $<TARGET_FILE:sare> --workdir ${CMAKE_CURRENT_BINARY_DIR}
    DEPENDS sare
    USES_TERMINAL
    COMMENT "sare emg summary's spectral stage: its cost, and MDF/MNF against scipy.signal.welch")
endif()
