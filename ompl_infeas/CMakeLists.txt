# libompl_infeas: the planner library. Its public headers live under ompl_infeas/ and are
# included as <ompl_infeas/...>; the generated config.h sits in the build tree beside them.

if(OMPL_INFEAS_HAVE_CUDA)
  set(OMPL_INFEAS_WITH_CUDA_VALUE 1)
  string(REPLACE ";" "," OMPL_INFEAS_CUDA_ARCHITECTURES_STRING "${CMAKE_CUDA_ARCHITECTURES}")
else()
  set(OMPL_INFEAS_WITH_CUDA_VALUE 0)
  set(OMPL_INFEAS_CUDA_ARCHITECTURES_STRING "")
endif()
configure_file(core/config.h.in "${PROJECT_BINARY_DIR}/include/ompl_infeas/core/config.h" @ONLY)

# Include paths shared by the library, the CUDA kernels and the tests.
add_library(ompl_infeas_headers INTERFACE)
target_include_directories(ompl_infeas_headers INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(ompl_infeas_headers INTERFACE cxx_std_17)

add_library(ompl_infeas
  core/version.cpp
  coxeter/coxeter_triangulation.cpp
  manifold/implicit_function.cpp
  tracing/manifold_tracer.cpp
  tracing/sort_by_key.cpp
  tracing/subdivision_template.cpp
  tracing/batch_triangulation.cpp
  tracing/separation.cpp
  tracing/edge_budget.cpp
  tracing/subdivision_shares.cpp
  scene/robot_loader.cpp
  scene/scene_loader.cpp
  scene/scene_checker.cpp
  scene/ompl_setup.cpp
  scene/motion_resolution.cpp
  scene/inert_joints.cpp
  learning/kernel_row_cache.cpp
  learning/smo_solver.cpp
  learning/manifold_learner.cpp
  learning/training_set.cpp
  learning/unit_cloud.cpp
  learning/medial_labels.cpp
  learning/pocket_samples.cpp
  learning/inner_side.cpp
  learning/seed_sampler.cpp
  proof/verify_proof.cpp
  proof/proof_file.cpp
  proof/intersection_points.cpp
  proof/facet_certification.cpp
  proof/level_patches.cpp
  proof/patch_probe.cpp
  proof/level_retrace.cpp
  proof/proof_scene.cpp
  proof/proof_input.cpp
  planner/infeasibility_prm.cpp
  planner/free_near.cpp
  planner/device_subdivision.cpp
  cuda/device_list.cpp
  cuda/facet_examiner.cpp
  render/canvas.cpp
  render/zero_set.cpp
  render/picture.cpp
  render/cspace_picture.cpp
  render/workspace_picture.cpp
  render/viewer_page.cpp
  render/viewer_html.cpp)
add_library(ompl_infeas::ompl_infeas ALIAS ompl_infeas)
if(NOT OMPL_INFEAS_HAVE_CUDA)
  target_sources(ompl_infeas PRIVATE cuda/devices_unavailable.cpp cuda/collision_checker_unavailable.cpp
    cuda/rbf_evaluator_unavailable.cpp cuda/subdivider_unavailable.cpp cuda/tracer_unavailable.cpp
    cuda/fault_injection_unavailable.cpp cuda/facet_certifier_unavailable.cpp)
endif()
set_target_properties(ompl_infeas PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(ompl_infeas
  PUBLIC ompl_infeas_headers ompl::ompl Eigen3::Eigen Boost::boost Threads::Threads
  PRIVATE ompl_infeas_warnings NLopt::nlopt_cxx yaml-cpp urdfdom::urdfdom_model PkgConfig::cairo)
