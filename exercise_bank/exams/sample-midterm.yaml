id: sample-midterm
title: Robotics 1 - Midterm (motors, transmissions, encoders)
course: Robotics 1
instructions: |
  Answer every part. Give numbers in the unit asked for, with at least three
  significant figures; exact forms such as `2*pi/4096` or `30 deg` are accepted.
  Write each answer next to its key (for example `1.a`) in your submission file.
questions:
  - template: absolute-encoder-reduction
    points: 8
  - template: multiturn-encoder-sizing
    points: 7
  - template: gray-code-multiturn
    points: 7
  - template: harmonic-drive-chain
    points: 7
  - template: optimal-reduction-ratio
    points: 8
  - template: two-stage-transmission
    points: 8
