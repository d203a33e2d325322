# Spatial 3-DOF elbow arm (data/robots/elbow3.urdf) touching a horizontal plate in front of
# it, with a height range; gravity along -z. The plate stays inside the arm's reach (the
# stretched-out arm is singular: tests/data/elbow3-singular.yaml has a region that reaches it).
# Uncertain: the forearm's mass, a payload at the tool and the elbow's friction.
robot:
  urdf: ../robots/elbow3.urdf
  base: base_link
  tip: tool
  task_space: [x, y, z]
workspace:
  polygon: [[0.30, -0.15], [0.50, -0.15], [0.50, 0.15], [0.30, 0.15]]
  height: [0.10, 0.30]
  max_joint_speed: 1.5
uncertainty:
  links:
    forearm: {mass: [1.8, 2.4]}
  payload: {link: tool, mass: [0.0, 0.5], com: [0, 0, 0]}
  friction: {elbow: {viscous: [0.0, 0.2], coulomb: [0.0, 0.3]}}
controller: {Kp: 100, Kv: 20}
compliance: {H0: 1.0e-5, omega: 20, directions: [z]}
environment: {model: spring, stiffness: 5.0e4}
certify: {rel_tol: 1.0e-4, time_limit: 30}
