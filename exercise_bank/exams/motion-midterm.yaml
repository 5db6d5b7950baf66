id: motion-midterm
title: Robotics 1 - Second midterm (trajectories, time scaling, kinematic control)
course: Robotics 1
instructions: |
  Answer every part. Angles in radians unless the part asks for degrees; give numbers
  with at least three significant figures (exact forms such as `pi/3` are accepted).
  Vectors are written in brackets, `[1.2, -0.5, 0]`. Questions 1, 3 and 5 are drawn
  at random from their topic, so neighbours have different questions.
questions:
  - topic: joint-trajectories
    difficulty: 2
    points: 7
  - template: trapezoid-minimum-time
    points: 6
  - topic: cartesian-trajectories
    points: 7
  - template: time-scaling-two-joint-quintic
    points: 6
  - topic: kinematic-control
    points: 7
  - template: orientation-axis-angle-planning
    points: 7
