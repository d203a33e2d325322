# The elbow arm with a contact region that reaches the stretched-out (singular) arm: alpha_JI is
# unbounded here, and cstab must say so (tests/test_bounds.cpp).
robot:
  urdf: ../../data/robots/elbow3.urdf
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
