# Franka Emika Panda (Gaz et al. 2019 identified parameters). J must be square (section II):
# with six task coordinates the chain is joints 2-7, joint 1 held at 0 by taking panda_link1
# as the base (as the paper locked motor 2 of its robot). Contact: a table-top region with
# a height range, tool pointing down.
robot:
  urdf: ../robots/panda.urdf
  base: panda_link1
  tip: panda_link8
  task_space: [x, y, z, rx, ry, rz]
workspace:
  polygon: [[0.40, -0.20], [0.65, -0.20], [0.65, 0.20], [0.40, 0.20]]
  height: [-0.15, 0.15]
  max_joint_speed: 1.0
uncertainty:
  payload: {link: panda_link7, mass: [0.0, 1.0], com: [0, 0, [0.05, 0.15]]}
  friction:
    panda_joint4: {viscous: [0.0, 0.1], coulomb: [0.0, 0.5]}
controller: {Kp: 100, Kv: 20}
compliance: {H0: 1.0e-6, omega: 20, directions: [z]}
environment: {model: spring, stiffness: 1.0e5}
certify: {rel_tol: 1.0e-3, time_limit: 300}
