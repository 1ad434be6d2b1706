cmake_minimum_required(VERSION 3.16)
project(llama_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)

add_message_files(FILES
  GaitCommand.msg
  StrideReport.msg
  StridePlanElement.msg
  StridePlan.msg
  PowerState.msg
  SimStatus.msg
)
add_service_files(FILES
  PredictStride.srv
  MakeStridePlan.srv
)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)
