mmgkit_add_library(simulate
  src/model.cc
  src/simulation.cc
  src/self_propulsion.cc
  src/analysis.cc
  src/manoeuvre_analysis.cc
  src/engine.cc
  src/imo.cc
  src/sensitivity.cc
  src/coefficients.cc
  src/uncertainty.cc
  src/spectra.cc
  src/thruster_force.cc
  src/equilibrium.cc
  src/course_keeping.cc
  src/replay.cc)
target_link_libraries(mmgkit_simulate PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:Boost::headers>)
