# Spatial 3-DOF elbow arm (data/robots/elbow3.urdf) touching a horizontal plate in front of
# it, with a height range; gravity along -z.
robot:
  urdf: ../robots/elbow3.urdf
  base: base_link
  tip: tool
  task_space: [x, y, z]
workspace:
  polygon: [[0.35, -0.20], [0.65, -0.20], [0.65, 0.20], [0.35, 0.20]]
  height: [0.10, 0.30]
  max_joint_speed: 1.5
controller: {Kp: 100, Kv: 20}
compliance: {H0: 1.0e-5, omega: 20, directions: [z]}
environment: {model: spring, stiffness: 5.0e4}
certify: {rel_tol: 1.0e-4, time_limit: 30}
