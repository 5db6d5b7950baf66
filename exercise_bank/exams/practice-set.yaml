id: practice-set
title: Robotics 1 - Practice set (one question of every topic)
course: Robotics 1
instructions: |
  A practice set with one question of every topic of the course, drawn at random for
  each variant. Every answer is graded with its reason; the key has the worked
  solutions.
questions:
  - topic: motors
  - topic: transmissions
  - topic: encoders
  - topic: dh
  - topic: inverse-kinematics
  - topic: jacobians
  - topic: singularities
  - topic: differential-kinematics
  - topic: statics
  - topic: joint-trajectories
  - topic: cartesian-trajectories
  - topic: kinematic-control
  - topic: time-scaling
