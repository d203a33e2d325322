# PUMA 560 (Armstrong, Khatib & Burdick 1986 parameters) polishing a horizontal plate in
# front of it: tool position over a 0.3 m x 0.3 m square at 0.0-0.1 m height.
robot:
  urdf: ../robots/puma560.urdf
  base: base_link
  tip: flange
  task_space: [x, y, z, rx, ry, rz]
workspace:
  polygon: [[0.35, -0.15], [0.65, -0.15], [0.65, 0.15], [0.35, 0.15]]
  height: [0.0, 0.1]
  max_joint_speed: 1.0
uncertainty:
  payload: {link: link6, mass: [0.0, 1.0], com: [0, 0, [0.0, 0.05]]}
controller: {Kp: 64, Kv: 16}
compliance: {H0: 1.0e-6, omega: 20, directions: [z]}
environment: {model: spring, stiffness: 1.0e5}
certify: {rel_tol: 1.0e-3, time_limit: 120}
