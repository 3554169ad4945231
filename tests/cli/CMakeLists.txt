# The command-line tool as a user runs it.
function(ompl_infeas_add_cli_test name)
  cmake_parse_arguments(arg "" "ARGS;EXIT;OUTPUT;REJECT" "" ${ARGN})
  # A ';' in OUTPUT or REJECT splits the regex into a list: the test would match its first part
  # only (it did, unnoticed, until 2026-12-24). Write '.' for a ';' in a regex.
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "cli test '${name}': unexpected arguments '${arg_UNPARSED_ARGUMENTS}' (a ';' in a regex? write '.')")
  endif()
  set(reject)
  if(DEFINED arg_REJECT)
    set(reject "-DREJECT_OUTPUT=${arg_REJECT}")
  endif()
  add_test(NAME "cli: ${name}"
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:ompl_infeas_cli> "-DARGS=${arg_ARGS}"
            -DEXPECT_EXIT=${arg_EXIT} "-DEXPECT_OUTPUT=${arg_OUTPUT}" ${reject}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/run_and_match.cmake")
  set_tests_properties("cli: ${name}" PROPERTIES LABELS cli)
endfunction()

ompl_infeas_add_cli_test(version ARGS --version EXIT 0
  OUTPUT "ompl_infeas ${PROJECT_VERSION}\nOMPL 1\\.([6-9]|[1-9][0-9])\\.[0-9]+ .*CUDA backend: ")
ompl_infeas_add_cli_test(help ARGS --help EXIT 0
  OUTPUT "usage: ompl_infeas prove.*ompl_infeas certify SCENE PROOF OUT.*ompl_infeas repack PROOF OUT.*ompl_infeas COMMAND --help")
# Each command's --help is its full usage on stdout, exit 0: every option the command parses.
ompl_infeas_add_cli_test(prove-help ARGS "prove|--help" EXIT 0
  OUTPUT "usage: ompl_infeas prove SCENE.*--set PARAMETER=VALUE.*--refused FILE.*--keep-inert-joints.*exit: 0 path found, 10 proven infeasible")
ompl_infeas_add_cli_test(certify-help ARGS "certify|-h" EXIT 0
  OUTPUT "usage: ompl_infeas certify SCENE PROOF OUT.*--patch-step S.*--patch-target value\\|probe.*--patch-shape gaussian\\|wendland.*--finer F.*--backend auto\\|cpu\\|cuda.*--retry-facets T.*--refused FILE.*exit: 0 certified")
ompl_infeas_add_cli_test(verify-help ARGS "verify|--help" EXIT 0 OUTPUT "usage: ompl_infeas verify SCENE PROOF.*exit: 0 valid, 1 invalid")
ompl_infeas_add_cli_test(info-help ARGS "info|--help" EXIT 0 OUTPUT "usage: ompl_infeas info SCENE")
ompl_infeas_add_cli_test(render-help ARGS "render|--help" EXIT 0 OUTPUT "usage: ompl_infeas render SCENE.*--view auto")
ompl_infeas_add_cli_test(unknown-command ARGS frobnicate EXIT 2
  OUTPUT "unknown command 'frobnicate'.*usage: ompl_infeas")

# prove / verify / info on the shipped point-robot scenes, with their documented exit codes.
set(scenes "${PROJECT_SOURCE_DIR}/scenes")
ompl_infeas_add_cli_test(info ARGS "info|${scenes}/planar3_post.yaml" EXIT 0
  OUTPUT "scene planar3_post.*expect: infeasible, feasible twin planar3_post_far.yaml.*joint1")
ompl_infeas_add_cli_test(prove-feasible ARGS "prove|${scenes}/point2d_open_goal.yaml|--time|30|--quiet" EXIT 0
  OUTPUT "path found")
ompl_infeas_add_cli_test(prove-infeasible
  ARGS "prove|${scenes}/point2d_enclosed_goal.yaml|--time|120|--proof|${CMAKE_CURRENT_BINARY_DIR}/enclosed.proof|--render|${CMAKE_CURRENT_BINARY_DIR}/enclosed.png"
  EXIT 10 OUTPUT "cycle +1:.*picture written to .*enclosed.png.*proven infeasible.*proof written")
ompl_infeas_add_cli_test(verify-valid ARGS "verify|${scenes}/point2d_enclosed_goal.yaml|${CMAKE_CURRENT_BINARY_DIR}/enclosed.proof"
  EXIT 0 OUTPUT "verdict: VALID")
ompl_infeas_add_cli_test(verify-other-scene ARGS "verify|${scenes}/point2d_open_goal.yaml|${CMAKE_CURRENT_BINARY_DIR}/enclosed.proof"
  EXIT 1 OUTPUT "is valid \\(collision-free\\).*verdict: INVALID")
set_tests_properties("cli: verify-valid" "cli: verify-other-scene" PROPERTIES DEPENDS "cli: prove-infeasible")
# The saved paper-level proof (format version 1): valid at level vertices, two facets through free space.
ompl_infeas_add_cli_test(verify-level-vertices
  ARGS "verify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof"
  EXIT 0 OUTPUT "facets: 116 of 118 facets certified, 2 with a collision-free point.*verdict: VALID \\(level vertices\\)")
ompl_infeas_add_cli_test(prove-certified
  ARGS "prove|${scenes}/point2d_enclosed_goal.yaml|--time|120|--quiet|--set|proof_level=certified|--proof|${CMAKE_CURRENT_BINARY_DIR}/certified.proof"
  EXIT 10 OUTPUT "proven infeasible.*level 'certified'.*proof written")
ompl_infeas_add_cli_test(verify-certified ARGS "verify|${scenes}/point2d_enclosed_goal.yaml|${CMAKE_CURRENT_BINARY_DIR}/certified.proof"
  EXIT 0 OUTPUT "facets: [0-9]+ of [0-9]+ facets certified \\([0-9]+ pieces.*verdict: VALID \\(level certified\\)")
set_tests_properties("cli: verify-certified" PROPERTIES DEPENDS "cli: prove-certified")
# certify-NAME certifies the room's saved chord proof with OPTIONS (a |-list), its output matching
# OUTPUT; verify-NAME then checks the written proof at level certified, and
# verify-NAME-open-twin rejects it on the open twin, whose room has a door. SCENE and TWIN name
# other scene files for the same proof (default: the room and its open twin); PROOF another
# proof file to certify (default: the chord proof).
function(ompl_infeas_add_certify_chain name)
  cmake_parse_arguments(arg "" "OPTIONS;OUTPUT;SCENE;TWIN;PROOF" "" ${ARGN})
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "certify chain '${name}': unexpected arguments '${arg_UNPARSED_ARGUMENTS}' (a ';' in a regex? write '.')")
  endif()
  if(NOT arg_SCENE)
    set(arg_SCENE "${scenes}/point2d_enclosed_goal.yaml")
    set(arg_TWIN "${scenes}/point2d_open_goal.yaml")
  endif()
  if(NOT arg_PROOF)
    set(arg_PROOF "${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal_chord.proof")
  endif()
  set(written "${CMAKE_CURRENT_BINARY_DIR}/${name}.proof")
  set(args "certify|${arg_SCENE}|${arg_PROOF}|${written}")
  if(arg_OPTIONS)
    string(APPEND args "|${arg_OPTIONS}")
  endif()
  ompl_infeas_add_cli_test(certify-${name} ARGS "${args}" EXIT 0 OUTPUT "${arg_OUTPUT}")
  ompl_infeas_add_cli_test(verify-${name} ARGS "verify|${arg_SCENE}|${written}"
    EXIT 0 OUTPUT "verdict: VALID \\(level certified\\)")
  ompl_infeas_add_cli_test(verify-${name}-open-twin ARGS "verify|${arg_TWIN}|${written}"
    EXIT 1 OUTPUT "verdict: INVALID")
  set_tests_properties("cli: verify-${name}" "cli: verify-${name}-open-twin" PROPERTIES DEPENDS "cli: certify-${name}")
endfunction()
# certify: a proof refused for one chord is certified at its first shifted level, and the
# result verifies; the saved paper-level proof (its corners' free points) is not, and nothing is
# written; on the open twin nothing is certified.
ompl_infeas_add_certify_chain(shifted
  OUTPUT "level M = 0: 116 edges.*1 with a collision-free point.*level M = -0\\.0[0-9]+: .*120 of 120 facets certified.*certified: written to")
ompl_infeas_add_cli_test(certify-not
  ARGS "certify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|${CMAKE_CURRENT_BINARY_DIR}/never.proof"
  EXIT 1 OUTPUT "2 with a collision-free point.*free vertices. not valid at level vertices.*not certified")
# With --refused, the best refused surface of that run (M = 0: the proof's own) is written, and
# verify takes it at level vertices; without a file name the option is refused.
ompl_infeas_add_cli_test(certify-refused
  ARGS "certify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|${CMAKE_CURRENT_BINARY_DIR}/never.proof|--refused|${CMAKE_CURRENT_BINARY_DIR}/refused_surface.proof"
  EXIT 1 OUTPUT "not certified
refused surface \\(level M = 0: 116 of 118 facets certified, 2 with a collision-free point.*\\) written to .*refused_surface\\.proof")
ompl_infeas_add_cli_test(verify-refused-surface
  ARGS "verify|${scenes}/point2d_enclosed_goal.yaml|${CMAKE_CURRENT_BINARY_DIR}/refused_surface.proof"
  EXIT 0 OUTPUT "verdict: VALID \\(level vertices\\)")
set_tests_properties("cli: verify-refused-surface" PROPERTIES DEPENDS "cli: certify-refused")
ompl_infeas_add_cli_test(certify-refused-no-file
  ARGS "certify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|x.proof|--refused"
  EXIT 2 OUTPUT "--refused needs a value")
ompl_infeas_add_cli_test(certify-open-twin
  ARGS "certify|${scenes}/point2d_open_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal_chord.proof|${CMAKE_CURRENT_BINARY_DIR}/never.proof"
  EXIT 1 OUTPUT "not valid at level vertices")
# With no shifted level, patches at the chord's failure mend it instead (docs/planner.md, "Local
# patches"); the result is a version 3 file that verifies, and on the open twin it is invalid.
ompl_infeas_add_certify_chain(patched OPTIONS "--levels|0|--patches|3"
  OUTPUT "level M = 0: 116 edges.*1 with a collision-free point.*patching from level M = 0\n.*patch round 1 \\(1 patches\\): [0-9]+ edges, 0 free vertices. 116 of 116 facets certified.*certified: written to")
ompl_infeas_add_cli_test(certify-bad-patches
  ARGS "certify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|x|--patches|2|--patch-width|0"
  EXIT 2 OUTPUT "--patch-width must be a number 0.5-100, got '0'")
# The probed target (proof/patch_probe.h) mends the same chord from the room's walls, not from
# the function's value there.
ompl_infeas_add_certify_chain(probed OPTIONS "--levels|0|--patches|3|--patch-target|probe"
  OUTPUT "patching from level M = 0\n.*patch round 1 \\(1 patches\\): [0-9]+ edges, 0 free vertices. 122 of 122 facets certified.*certified: written to")
# Wendland patches (zero beyond their support) mend the same chord; the proof is a version 4 file.
ompl_infeas_add_certify_chain(wendland OPTIONS "--levels|0|--patches|3|--patch-shape|wendland"
  OUTPUT "patching from level M = 0\n.*patch round 1 \\(1 patches\\): [0-9]+ edges, 0 free vertices. 116 of 116 facets certified.*certified: written to")
ompl_infeas_add_cli_test(certify-bad-patch-shape
  ARGS "certify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|x|--patches|2|--patch-shape|box"
  EXIT 2 OUTPUT "--patch-shape must be 'gaussian' or 'wendland', got 'box'")
ompl_infeas_add_cli_test(certify-bad-patch-target
  ARGS "certify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|x|--patches|2|--patch-target|far"
  EXIT 2 OUTPUT "--patch-target must be 'value' or 'probe', got 'far'")
# On a lattice three times finer the chord is shallow enough to stay in the wall: the proof's own
# function, at level 0, is certified there (docs/planner.md, "Finer lattices").
ompl_infeas_add_certify_chain(finer OPTIONS "--levels|0|--finer|3"
  OUTPUT "traced on a lattice 3 times finer: lambda 0\\.00333.*level M = 0: [0-9]+ edges, 0 free vertices. 354 of 354 facets certified.*certified: written to")
# Pull-back rounds, end to end: in tests/data/point2d_thin_room.yaml (the room's band, thin at two
# short stretches of its outer side) the chord proof's first shifted level meets free space at
# three vertices and the patch at its own level's corner chord at one; with one round, no step
# back follows it, and the shifted level, pulled back toward M = 0 at its three vertices, is
# certified (docs/planner.md, "Pull-back rounds").
ompl_infeas_add_certify_chain(pulled-back OPTIONS "--levels|1|--patches|1|--patch-step|4"
  SCENE "${PROJECT_SOURCE_DIR}/tests/data/point2d_thin_room.yaml"
  TWIN "${PROJECT_SOURCE_DIR}/tests/data/point2d_thin_room_open.yaml"
  OUTPUT "level M = 0: 116 edges, 0 free vertices. 115 of 116 facets certified, 1 with a collision-free point.*level M = -0\\.0396[0-9]*: 120 edges, 3 free vertices. not valid.*patching from level M = 0\n.*patch round 1 \\(1 patches\\): 116 edges, 1 free vertices. not valid.*pulling back level M = -0\\.0396[0-9]* at its 3 free vertices\n.*patch round 1 \\([0-9]+ patches\\): 120 edges, 0 free vertices. 120 of 120 facets certified.*certified: written to")
# Step backs, end to end: with a second round, the patch that met free space at one vertex steps
# back there by half its change, and that surface is certified (docs/planner.md, "Step backs").
ompl_infeas_add_certify_chain(stepped-back OPTIONS "--levels|1|--patches|3|--patch-step|4"
  SCENE "${PROJECT_SOURCE_DIR}/tests/data/point2d_thin_room.yaml"
  TWIN "${PROJECT_SOURCE_DIR}/tests/data/point2d_thin_room_open.yaml"
  OUTPUT "patching from level M = 0\npatch round 1 \\(1 patches\\): 116 edges, 1 free vertices. not valid at level vertices[^\n]*\npatch round 2 \\(2 patches\\): 116 edges, 0 free vertices. 116 of 116 facets certified.*certified: written to")
# Patches of one function share a shape: the stepped-back proof's Gaussian patches take no
# Wendland ones, said before any certification.
ompl_infeas_add_cli_test(certify-patch-shape-mixed
  ARGS "certify|${PROJECT_SOURCE_DIR}/tests/data/point2d_thin_room.yaml|${CMAKE_CURRENT_BINARY_DIR}/stepped-back.proof|${CMAKE_CURRENT_BINARY_DIR}/never.proof|--levels|0|--patches|1|--patch-shape|wendland"
  EXIT 2 OUTPUT "stepped-back\\.proof: its function already has 2 patches of shape gaussian. --patch-shape wendland cannot add to them")
set_tests_properties("cli: certify-patch-shape-mixed" PROPERTIES DEPENDS "cli: certify-stepped-back")
# Without patch rounds nothing is pulled back: the same scene is not certified.
ompl_infeas_add_cli_test(certify-thin-room-no-patches
  ARGS "certify|${PROJECT_SOURCE_DIR}/tests/data/point2d_thin_room.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal_chord.proof|${CMAKE_CURRENT_BINARY_DIR}/never.proof|--levels|1"
  EXIT 1 OUTPUT "3 free vertices. not valid at level vertices \\[[0-9.]+ s\\]\nnot certified")
# The thin room's feasible twin has its path.
ompl_infeas_add_cli_test(prove-thin-room-open ARGS "prove|${PROJECT_SOURCE_DIR}/tests/data/point2d_thin_room_open.yaml|--time|30|--quiet"
  EXIT 0 OUTPUT "path found")
ompl_infeas_add_cli_test(certify-bad-finer
  ARGS "certify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|x|--finer|0.5"
  EXIT 2 OUTPUT "--finer must be a number 1-4, got '0.5'")
# --backend cpu: the same chain with the facets examined on the CPU only (the default, auto,
# examines them on a usable GPU first, with the same verdicts).
ompl_infeas_add_certify_chain(shifted-cpu OPTIONS "--backend|cpu"
  OUTPUT "level M = 0: 116 edges.*1 with a collision-free point.*level M = -0\\.0[0-9]+: .*120 of 120 facets certified.*certified: written to")
ompl_infeas_add_cli_test(certify-bad-backend
  ARGS "certify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|x|--backend|gpu"
  EXIT 2 OUTPUT "--backend must be auto, cpu or cuda, got 'gpu'")
ompl_infeas_add_cli_test(certify-bad-retry-facets
  ARGS "certify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|x|--retry-facets|-1"
  EXIT 2 OUTPUT "--retry-facets must be an integer 0-1000 \\(verify retries no more\\), got '-1'")
# More than verify retries would certify proofs that verify refuses.
ompl_infeas_add_cli_test(certify-retry-facets-beyond-verify
  ARGS "certify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|x|--retry-facets|1001"
  EXIT 2 OUTPUT "--retry-facets must be an integer 0-1000 \\(verify retries no more\\), got '1001'")
ompl_infeas_add_cli_test(certify-bad-levels
  ARGS "certify|${scenes}/point2d_enclosed_goal.yaml|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|x|--levels|many"
  EXIT 2 OUTPUT "--levels must be an integer 0-16, got 'many'")
# Held joints: the roll about the point robot's sphere moves no collision geometry, so prove
# holds it and proves the 2-D problem of x and y; verify and certify check that it is inert in
# the scene they are given, and the feasible twin still has its path.
set(data "${PROJECT_SOURCE_DIR}/tests/data")
ompl_infeas_add_cli_test(info-inert ARGS "info|${data}/point2d_roll_enclosed.yaml" EXIT 0
  OUTPUT "roll .*inert: moves no collision geometry")
ompl_infeas_add_cli_test(prove-held-joint
  ARGS "prove|${data}/point2d_roll_enclosed.yaml|--time|120|--set|proof_level=certified|--proof|${CMAKE_CURRENT_BINARY_DIR}/held.proof"
  EXIT 10 OUTPUT "joint 'roll' moves no collision geometry: held at its start value 0\\.5.*planning in the 2-D problem of the other joints.*proven infeasible.*level 'certified'.*proof written")
ompl_infeas_add_cli_test(verify-held-joint ARGS "verify|${data}/point2d_roll_enclosed.yaml|${CMAKE_CURRENT_BINARY_DIR}/held.proof"
  EXIT 0 OUTPUT "holds 1 joint\\(s\\).*2-D problem.*verdict: VALID \\(level certified\\)")
ompl_infeas_add_cli_test(verify-held-not-inert ARGS "verify|${data}/point2d_roll_offset.yaml|${CMAKE_CURRENT_BINARY_DIR}/held.proof"
  EXIT 1 OUTPUT "invalid: the held joint 'roll' moves collision geometry: a sphere it carries lies 0\\.03 m from its axis.*verdict: INVALID")
ompl_infeas_add_cli_test(certify-held-not-inert
  ARGS "certify|${data}/point2d_roll_offset.yaml|${CMAKE_CURRENT_BINARY_DIR}/held.proof|${CMAKE_CURRENT_BINARY_DIR}/never-held.proof"
  EXIT 1 OUTPUT "moves collision geometry.*not certified")
ompl_infeas_add_cli_test(verify-held-other-scene ARGS "verify|${scenes}/point2d_enclosed_goal.yaml|${CMAKE_CURRENT_BINARY_DIR}/held.proof"
  EXIT 2 OUTPUT "'roll' is not an active joint of the scene")
ompl_infeas_add_cli_test(render-held-joint
  ARGS "render|${data}/point2d_roll_enclosed.yaml|--proof|${CMAKE_CURRENT_BINARY_DIR}/held.proof|--out|${CMAKE_CURRENT_BINARY_DIR}/held.svg"
  EXIT 0 OUTPUT "wrote .*held.svg")
ompl_infeas_add_cli_test(render-held-not-inert
  ARGS "render|${data}/point2d_roll_offset.yaml|--proof|${CMAKE_CURRENT_BINARY_DIR}/held.proof|--out|${CMAKE_CURRENT_BINARY_DIR}/held-offset.svg"
  EXIT 0 OUTPUT "wrote .*held-offset\\.svg.*warning: .*point2d_roll_offset\\.yaml: the held joint 'roll' moves collision geometry.*not valid for it")
set_tests_properties("cli: verify-held-joint" "cli: verify-held-not-inert" "cli: certify-held-not-inert"
  "cli: verify-held-other-scene" "cli: render-held-joint" "cli: render-held-not-inert"
  PROPERTIES DEPENDS "cli: prove-held-joint")
ompl_infeas_add_cli_test(prove-held-twin ARGS "prove|${data}/point2d_roll_open.yaml|--time|60|--quiet" EXIT 0
  OUTPUT "path found.*the held ones may move as they like")
ompl_infeas_add_cli_test(prove-keep-inert ARGS "prove|${data}/point2d_roll_open.yaml|--time|60|--keep-inert-joints" EXIT 0
  OUTPUT "path found" REJECT "held|moves no collision geometry")
ompl_infeas_add_cli_test(prove-bad-scene ARGS "prove|${PROJECT_SOURCE_DIR}/tests/data/bad/unknown_joint.yaml" EXIT 2
  OUTPUT "robot.active_joints\\[1\\]")
ompl_infeas_add_cli_test(prove-refused-no-file ARGS "prove|${scenes}/point2d_open_goal.yaml|--refused" EXIT 2
  OUTPUT "--refused expects a file name")
ompl_infeas_add_cli_test(prove-bad-option ARGS "prove|${scenes}/point2d_open_goal.yaml|--time|soon" EXIT 2
  OUTPUT "--time expects a positive number")
ompl_infeas_add_cli_test(verify-bad-file ARGS "verify|${scenes}/point2d_enclosed_goal.yaml|${scenes}/point2d_open_goal.yaml"
  EXIT 2 OUTPUT "not an ompl_infeas proof file")

# repack: the chord proof without its points (format version 5) is read with the same points,
# certified along the same chain, and written back with them byte for byte; the old version 1
# proof's points, from the crossing rule of its day, are within verify's tolerance.
set(chord "${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal_chord.proof")
ompl_infeas_add_cli_test(repack-help ARGS "repack|--help" EXIT 0
  OUTPUT "usage: ompl_infeas repack PROOF OUT \\[--points computed\\|stored\\].*exit: 0 written, 1 points differ")
ompl_infeas_add_cli_test(repack-computed ARGS "repack|${chord}|${CMAKE_CURRENT_BINARY_DIR}/chord_computed.proof" EXIT 0
  OUTPUT "116 edges. 116 of their points computed again bit for bit, 0 more than 1e-09 off \\(at most 0\\)
wrote .*chord_computed\\.proof \\(points computed, 13850 bytes\\)")
ompl_infeas_add_certify_chain(repacked PROOF "${CMAKE_CURRENT_BINARY_DIR}/chord_computed.proof"
  OUTPUT "level M = 0: 116 edges.*1 with a collision-free point.*level M = -0\\.0[0-9]+: .*120 of 120 facets certified.*certified: written to")
ompl_infeas_add_cli_test(repack-stored
  ARGS "repack|${CMAKE_CURRENT_BINARY_DIR}/chord_computed.proof|${CMAKE_CURRENT_BINARY_DIR}/chord_stored.proof|--points|stored"
  EXIT 0 OUTPUT "chord_computed\\.proof: 116 edges. their points computed as it was read \\(it stores none\\)
wrote .*chord_stored\\.proof \\(points stored, 15689 bytes\\)")
add_test(NAME "cli: repack-round-trip"
  COMMAND ${CMAKE_COMMAND} -E compare_files "${chord}" "${CMAKE_CURRENT_BINARY_DIR}/chord_stored.proof")
set_tests_properties("cli: repack-round-trip" PROPERTIES LABELS cli DEPENDS "cli: repack-stored")
set_tests_properties("cli: certify-repacked" "cli: repack-stored" PROPERTIES DEPENDS "cli: repack-computed")
ompl_infeas_add_cli_test(repack-old-proof
  ARGS "repack|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|${CMAKE_CURRENT_BINARY_DIR}/old_computed.proof"
  EXIT 0 OUTPUT "118 edges. 12 of their points computed again bit for bit, 0 more than 1e-09 off \\(at most 5\\.[0-9]+e-12\\)")
ompl_infeas_add_cli_test(repack-same-file ARGS "repack|${chord}|${chord}" EXIT 2 OUTPUT "OUT is PROOF")
ompl_infeas_add_cli_test(repack-bad-points ARGS "repack|${chord}|x.proof|--points|both" EXIT 2
  OUTPUT "--points must be computed or stored, got 'both'")
ompl_infeas_add_cli_test(repack-bad-file ARGS "repack|${scenes}/point2d_open_goal.yaml|x.proof" EXIT 2
  OUTPUT "point2d_open_goal\\.yaml: not an ompl_infeas proof file")
ompl_infeas_add_cli_test(repack-one-file ARGS "repack|${chord}" EXIT 2 OUTPUT "expected PROOF and OUT")

# render: pictures and the viewer, and its errors.
ompl_infeas_add_cli_test(render-svg ARGS "render|${scenes}/planar3_post.yaml|--out|${CMAKE_CURRENT_BINARY_DIR}/planar3.svg"
  EXIT 0 OUTPUT "wrote .*planar3.svg")
ompl_infeas_add_cli_test(render-proof
  ARGS "render|${scenes}/point2d_enclosed_goal.yaml|--proof|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|--view|workspace|--out|${CMAKE_CURRENT_BINARY_DIR}/enclosed_workspace.png"
  EXIT 0 OUTPUT "wrote .*enclosed_workspace.png")
ompl_infeas_add_cli_test(render-bad-view ARGS "render|${scenes}/planar3_post.yaml|--view|sideways" EXIT 2
  OUTPUT "--view expects auto, cspace or workspace, not 'sideways'")
ompl_infeas_add_cli_test(render-cspace-6dof ARGS "render|${scenes}/ur5_6dof_cup.yaml|--view|cspace|--out|${CMAKE_CURRENT_BINARY_DIR}/ur5.png"
  EXIT 2 OUTPUT "needs 2 or 3 DoF. ur5_6dof_cup has 6")
ompl_infeas_add_cli_test(render-bad-proof ARGS "render|${scenes}/point2d_enclosed_goal.yaml|--proof|${scenes}/point2d_open_goal.yaml"
  EXIT 2 OUTPUT "not an ompl_infeas proof file")
ompl_infeas_add_cli_test(render-bad-extension ARGS "render|${scenes}/planar3_post.yaml|--out|${CMAKE_CURRENT_BINARY_DIR}/x.gif"
  EXIT 2 OUTPUT "x.gif: expected a file name ending in .svg or .png")
ompl_infeas_add_cli_test(render-proof-other-scene
  ARGS "render|${scenes}/planar3_post.yaml|--proof|${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof|--out|${CMAKE_CURRENT_BINARY_DIR}/y.png"
  EXIT 2 OUTPUT "the proof is for 2 DoF, the scene has 3")

# prove --set: planner parameters by name; unknown names and rejected values are bad input.
ompl_infeas_add_cli_test(prove-set-unknown ARGS "prove|${scenes}/point2d_open_goal.yaml|--set|no_such=1" EXIT 2
  OUTPUT "no parameter 'no_such'")
ompl_infeas_add_cli_test(prove-set-rejected ARGS "prove|${scenes}/point2d_open_goal.yaml|--set|colliding_labels=both" EXIT 2
  OUTPUT "rejected the value 'both'.*colliding_labels must be 'outer' or 'nearest', got 'both'")
ompl_infeas_add_cli_test(prove-set-outer
  ARGS "prove|${scenes}/point2d_enclosed_goal.yaml|--time|120|--seed|3|--set|colliding_labels=outer|--set|svm_c=1e4"
  EXIT 10 OUTPUT "proven infeasible")

# Soak (label "soak", outside the default run): the open twins of the six scenes with an inert
# joint, through prove as a user runs it, so with that joint held. A held joint must never turn a
# feasible problem into INFEASIBLE (exit 10): each run ends in a path (0) or the time limit (20).
add_test(NAME "cli: soak: held-joint twins are never proven infeasible"
  COMMAND bash -c "set -u; bad=0
    for twin in ur5_6dof_ball_open ur5_6dof_cup_open packbot_5dof_ball_open packbot_5dof_crate_open lwa4d_6dof_ball_open lwa4d_6dof_shelf_open; do
      for seed in 1 2 3; do
        $<TARGET_FILE:ompl_infeas_cli> prove ${scenes}/$twin.yaml --seed $seed --time 60 --set inner_samples=500 --set threads=1 > out.txt 2>&1; rc=$?
        echo \"$twin seed $seed: exit $rc: $(tail -n 1 out.txt)\"
        grep -q 'moves no collision geometry' out.txt || { echo \"$twin: no joint was held\"; bad=1; }
        if [ $rc -ne 0 ] && [ $rc -ne 20 ]; then bad=1; fi
      done
    done
    exit $bad"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties("cli: soak: held-joint twins are never proven infeasible" PROPERTIES LABELS soak TIMEOUT 1800)

# Soak: the hand-in-cup scenes at level certified, with the settings that certified them
# (benchmarks/RESULTS.md, "The hand-in-cup scenes certified"). Each scene must be certified by one
# of seeds 1-3; every proof written must be VALID at level certified under `verify` and refused
# on the open twin.
add_test(NAME "cli: soak: the hand-in-cup scenes are proven at level certified; their twins refuse the proofs"
  COMMAND bash -c "set -u; bad=0
    for scene in ur5_5dof_cup ur5_6dof_cup; do
      proven=0
      for seed in 1 2 3; do
        rm -f cup.proof
        $<TARGET_FILE:ompl_infeas_cli> prove ${scenes}/$scene.yaml --seed $seed --time 900 --set inner_samples=500 --set threads=1 --set free_point_samples=20 --set proof_level=certified --set patch_rounds=16 --set patch_width=2 --proof cup.proof > out.txt 2>&1; rc=$?
        echo \"$scene seed $seed: exit $rc: $(tail -n 2 out.txt | head -n 1)\"
        [ $rc -eq 10 ] || continue
        $<TARGET_FILE:ompl_infeas_cli> verify ${scenes}/$scene.yaml cup.proof > verify.txt 2>&1 || bad=1
        grep -q 'verdict: VALID (level certified)' verify.txt || { echo \"$scene seed $seed: $(tail -n 1 verify.txt)\"; bad=1; }
        $<TARGET_FILE:ompl_infeas_cli> verify ${scenes}/$scene'_open'.yaml cup.proof > twin.txt 2>&1
        [ $? -eq 1 ] || { echo \"$scene seed $seed: the open twin did not refuse the proof\"; bad=1; }
        proven=1
        break
      done
      [ $proven -eq 1 ] || { echo \"$scene: no seed of 1-3 certified\"; bad=1; }
    done
    rm -f cup.proof
    exit $bad"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties("cli: soak: the hand-in-cup scenes are proven at level certified; their twins refuse the proofs"
  PROPERTIES LABELS soak TIMEOUT 6000)
