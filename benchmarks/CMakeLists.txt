# komorebi-bench: the benchmark harness (its own, on the render graph's GPU timestamps;
# Google Benchmark's CPU-loop model does not fit GPU passes timed per frame). One job per
# file: sweep.* (what is measured), scenes.* (the fixed scenes and the radius knob),
# gpu_runner.* (frames and per-pass timings), errors.* (reference and error statistics),
# machine.* (bandwidth and byte bounds), whole_frame.*, skip_rows.* (the skip rules on and
# off), view_rows.* (the per-pixel view through kmr::Module), view_pareto.* (the view's run
# time against its error, every method on three scenes), forest_rows.* (instanced forests
# through komorebi-render, a process each), walk_rows.* (walking with wind through
# komorebi-walkthrough, a process each), targets.cpp, report.* (CSV, JSON, Markdown); plots.py
# draws the charts.
add_executable(komorebi-bench
  src/main.cpp
  src/sweep.cpp
  src/scenes.cpp
  src/gpu_runner.cpp
  src/errors.cpp
  src/machine.cpp
  src/whole_frame.cpp
  src/skip_rows.cpp
  src/view_rows.cpp
  src/view_passes.cpp
  src/view_pareto.cpp
  src/forest_rows.cpp
  src/walk_rows.cpp
  src/targets.cpp
  src/report.cpp)
target_link_libraries(komorebi-bench PRIVATE komorebi_samples_common komorebi::harness komorebi::graph komorebi::profile komorebi::reference
  komorebi::scene komorebi::sun CLI11::CLI11 nlohmann_json::nlohmann_json)
# The plots need Debian's python3-matplotlib: prefer the system interpreter to any other
# python3 on PATH (pyenv shims and the like).
find_program(KOMOREBI_PLOT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT KOMOREBI_PLOT_PYTHON)
  set(KOMOREBI_PLOT_PYTHON python3)
endif()
target_compile_definitions(komorebi-bench PRIVATE KOMOREBI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KOMOREBI_PLOT_PYTHON="${KOMOREBI_PLOT_PYTHON}")
komorebi_warnings(komorebi-bench)
