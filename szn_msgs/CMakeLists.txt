cmake_minimum_required(VERSION 3.16)
project(szn_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(action_msgs REQUIRED)

# One .msg per idea; every field carries a comment with its SI unit
# (test/test_msg_comments.py enforces it).
set(msg_files
  "msg/Zonotope.msg"
  "msg/ZonotopeSequence.msg"
  "msg/PedestrianTrack.msg"
  "msg/PedestrianTrackArray.msg"
  "msg/PedestrianPredictionArray.msg"
  "msg/LipState.msg"
  "msg/StepCommand.msg"
  "msg/Footstep.msg"
  "msg/FootstepPlan.msg"
  "msg/PlannerStatus.msg"
  "msg/JointCommand.msg"
  "msg/LowLevelStatus.msg"
)
# Goals as an action, as nav2_msgs/NavigateToPose (goal, result, feedback in one file).
set(action_files
  "action/NavigateToGoal.action"
)

rosidl_generate_interfaces(${PROJECT_NAME}
  ${msg_files}
  ${action_files}
  DEPENDENCIES builtin_interfaces std_msgs geometry_msgs action_msgs
)

ament_export_dependencies(rosidl_default_runtime)

if(BUILD_TESTING)
  find_package(ament_cmake_pytest REQUIRED)
  # Each test file is its own ctest entry so a failure names the behaviour that broke.
  ament_add_pytest_test(test_msg_comments test/test_msg_comments.py TIMEOUT 60)
  ament_add_pytest_test(test_msg_roundtrip test/test_msg_roundtrip.py TIMEOUT 180)
endif()

ament_package()
