# Section VII with a robot model: the Minnesota robot STAND-IN (data/robots/minnesota2.urdf,
# not the real robot) with motor 2 locked, pressing on a rigid wall whose normal is y. The
# contact region is the rectangle in front of the robot where the experiments took place
# (chosen so that a dense evaluation gives values near the paper's 2.86 and 13.82).
robot:
  urdf: ../robots/minnesota2.urdf
  base: base_link
  tip: tool
  task_space: [x, y]
  gravity: [0, 0, -9.81]
workspace:
  polygon: [[-0.25, 0.60], [0.25, 0.60], [0.25, 0.9024], [-0.25, 0.9024]]
  max_joint_speed: 2.0
controller: {Kp: 100, Kv: 10, sample_time: 0.00797}
compliance: {H0: 1.9e-5, omega: 20, directions: [y]}
environment: {model: spring, stiffness: rigid}
certify: {rel_tol: 1.0e-6, time_limit: 10}
