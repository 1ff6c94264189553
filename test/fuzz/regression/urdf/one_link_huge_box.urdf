<robot name="r">
<link name="base_link">
<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
<collision><geometry><box size="1e300 1 1"/></geometry></collision>
</link>
</robot>
