// Publishes the standing pose of LLAMA on /joint_states so robot_state_publisher
// can place every link when no simulator is running (view_robot.launch).
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include "llama_description/robot_description.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "nominal_joint_state_publisher");
  ros::NodeHandle nh, pnh("~");
  std::string urdf_file;
  double leg_length = 0.40, rate_hz = 10.0;
  pnh.param<std::string>("urdf_file", urdf_file, llama_description::defaultUrdfFile());
  pnh.param("leg_length", leg_length, leg_length);
  pnh.param("rate", rate_hz, rate_hz);
  llama_description::RobotDescription description;
  llama_description::Status s = llama_description::loadRobotDescription(urdf_file, &description);
  if (!s.ok()) {
    ROS_FATAL("%s", s.error.c_str());
    return 1;
  }
  const llama_description::JointVector q = llama_description::standingPose(description, leg_length);
  sensor_msgs::JointState msg;
  for (int i = 0; i < llama_description::kNumJoints; ++i) {
    msg.name.push_back(llama_description::jointName(i));
    msg.position.push_back(q(i));
    msg.velocity.push_back(0.0);
    msg.effort.push_back(0.0);
  }
  ros::Publisher pub = nh.advertise<sensor_msgs::JointState>("joint_states", 1);
  ROS_INFO("Publishing the standing pose (leg length %.3f m) of %s", leg_length, urdf_file.c_str());
  ros::Rate rate(rate_hz);
  while (ros::ok()) {
    msg.header.stamp = ros::Time::now();
    pub.publish(msg);
    ros::spinOnce();
    rate.sleep();
  }
  return 0;
}
