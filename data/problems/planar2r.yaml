# Planar 2R arm (data/robots/planar2r.urdf) pressing on an L-shaped region of a table in
# its plane; the L shape is where a joint-space grid misses the worst sigma_max(J^-1).
robot:
  urdf: ../robots/planar2r.urdf
  base: base_link
  tip: tool
  task_space: [x, y]
workspace:
  polygon: [[0.30, 0.10], [0.70, 0.10], [0.70, 0.25], [0.45, 0.25], [0.45, 0.50], [0.30, 0.50]]
  joint_limits: [[-3.14, 3.14], [0.05, 3.09]]
  max_joint_speed: 2.0
controller: {Kp: 100, Kv: 20}
compliance: {H0: 1.0e-5, omega: 20, directions: [y]}
environment: {model: spring, stiffness: 1.0e4}
certify: {rel_tol: 1.0e-6, time_limit: 10}
