<library path="lib/libsbmpo_planner_follower_plugin">
  <class name="sbmpo_planner/SbmpcFollower" type="sbmpo_planner::SbmpcFollower"
         base_class_type="llama_bullet_sim::PlanFollower">
    <description>SBMPC tracker (receding-horizon SBMPO back onto the plan, LPA* repairs) as the plan
      follower of llama_sim_run --tracker sbmpc.</description>
  </class>
</library>
