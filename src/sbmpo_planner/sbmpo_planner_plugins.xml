<library path="lib/libsbmpo_planner_plugin">
  <class name="sbmpo_planner/SbmpoGlobalPlanner" type="sbmpo_planner::SbmpoGlobalPlanner"
         base_class_type="sbmpo_planner::BaseGlobalPlanner">
    <description>SBMPO global planner: LPA* over strides sampled in (f, DY) and propagated through the
      learned stride model, energy or distance cost.</description>
  </class>
</library>
