id: rot-fixed-vs-current-axes
title: Rotations about fixed and about current axes
topic: differential-kinematics
section: "7.3"
difficulty: 2
tags: [rotation-matrix, fixed-axes, current-axes, homogeneous-transform, composition]
params:
  ax1: {choice: [x, y, z]}
  ax2: {choice: [x, y, z]}
  ax3: {choice: [x, y, z]}
  ang1: {choice: [-90, -60, -45, -30, 30, 45, 60, 90, 120]}
  ang2: {choice: [-90, -60, -45, -30, 30, 45, 60, 90, 120]}
  ang3: {choice: [-90, -60, -45, -30, 30, 45, 60, 90, 120]}
  w2: {choice: [fixed, current]}
  axt: {choice: [x, y, z]}
  wt: {choice: [fixed, current]}
  dist: {real: [0.2, 1.0], step: 0.1}
constraints: ["ax1 != ax2", "ax2 != ax3", "ax1 != ax3"]
compute:
  w3: "'current' if w2 == 'fixed' else 'fixed'"
  steps: "[('R' + ax1, radians(ang1)), ('R' + ax2, radians(ang2), w2), ('R' + ax3, radians(ang3), w3)]"
  R: "round(rotations.compose_rotations(steps), 12) + 0.0"
  R_all_current: "rotations.compose_rotations([('R' + ax1, radians(ang1)), ('R' + ax2, radians(ang2)), ('R' + ax3, radians(ang3))])"
  R_all_fixed: "rotations.compose_rotations([('R' + ax1, radians(ang1)), ('R' + ax2, radians(ang2)), ('R' + ax3, radians(ang3))], axes='fixed')"
  R_swapped: "rotations.compose_rotations([('R' + ax1, radians(ang1)), ('R' + ax2, radians(ang2), w3), ('R' + ax3, radians(ang3), w2)])"
  k_t: "0 if axt == 'x' else (1 if axt == 'y' else 2)"
  wt_other: "'current' if wt == 'fixed' else 'fixed'"
  T: "rotations.compose_transforms(steps + [('T' + axt, dist, wt)])"
  p: "round(T[0:3, 3], 12) + 0.0"
  p_other: "rotations.compose_transforms(steps + [('T' + axt, dist, wt_other)])[0:3, 3]"
  theta_deg: "degrees(rotations.axis_angle_from_matrix(R).angle)"
checks:
  fixed_translation_is_along_the_fixed_axis: "wt == 'current' or norm(p - dist * eye(3)[:, k_t]) < 1e-9"
  current_translation_is_along_the_new_axis: "wt == 'fixed' or norm(p - dist * R[:, k_t]) < 1e-9"
degenerate:
  rules_indistinguishable: "min(norm(R - R_all_current), norm(R - R_all_fixed), norm(R - R_swapped)) < 0.05"
  translation_frames_indistinguishable: "norm(p - p_other) < 0.05"
statement: |
  A frame $F$ is initially coincident with the fixed frame $F_0$. It is moved by the
  following operations, performed in this order (angles in degrees, positive
  counterclockwise about the axis by the right-hand rule):

  - (1) a rotation by ${{ ang1 }}^\circ$ about the axis ${{ ax1 }}$ (at the start the current and the fixed axes coincide);
  - (2) a rotation by ${{ ang2 }}^\circ$ about the {% if w2 == 'fixed' %}**fixed** axis ${{ ax2 }}_0${% else %}**current** axis ${{ ax2 }}$ of $F${% endif %};
  - (3) a rotation by ${{ ang3 }}^\circ$ about the {% if w3 == 'fixed' %}**fixed** axis ${{ ax3 }}_0${% else %}**current** axis ${{ ax3 }}$ of $F${% endif %};
  - (4) a translation by ${{ dist }}$ m along the {% if wt == 'fixed' %}**fixed** axis ${{ axt }}_0${% else %}**current** axis ${{ axt }}$ of $F${% endif %}.

  All answers are in the components of $F_0$.
parts:
  a:
    prompt: The rotation matrix ${}^0R_F$ after the three rotations.
    answer: R
    kind: matrix
    atol: 0.005
    points: 3
    mistakes:
      - answer: R_all_current
        feedback: >-
          This multiplies every rotation on the right, as if all were about the current axes:
          a rotation about a fixed axis multiplies on the LEFT of what was there.
      - answer: R_all_fixed
        feedback: >-
          This multiplies every rotation on the left, as if all were about the fixed axes:
          a rotation about a current axis multiplies on the RIGHT of what was there.
      - answer: R_swapped
        feedback: >-
          The two rules are swapped: about the current axes post-multiply (R <- R R_k), about
          the fixed axes pre-multiply (R <- R_k R).
  b:
    prompt: The position ${}^0p$ of the origin of $F$ after the translation, in metres.
    answer: p
    kind: vector
    unit: m
    atol: 0.002
    points: 2
    mistakes:
      - answer: p_other
        feedback: >-
          This translates along the axis of the other frame: along a current axis the step is
          d times that column of 0R_F; along a fixed axis it is d times the unit vector of F0.
  c:
    prompt: The angle $\theta \in [0^\circ, 180^\circ]$ of the final orientation ${}^0R_F$ in its axis-angle representation.
    answer: theta_deg
    kind: number
    unit: deg
    atol: 0.3
    points: 1
solution:
  - title: The rule
    formula: '\text{current axis: } R \to R\,R_k(\varphi),\qquad \text{fixed axis: } R \to R_k(\varphi)\,R'
    result: ''
  - title: Rotation matrix
    formula: >-
      {% if w2 == 'fixed' %}{}^0R_F = R_{ {{- ax2 -}} }({{ ang2 }}^\circ)\,R_{ {{- ax1 -}} }({{ ang1 }}^\circ)\,R_{ {{- ax3 -}} }({{ ang3 }}^\circ){% else %}{}^0R_F = R_{ {{- ax3 -}} }({{ ang3 }}^\circ)\,R_{ {{- ax1 -}} }({{ ang1 }}^\circ)\,R_{ {{- ax2 -}} }({{ ang2 }}^\circ){% endif %}
    result: '= {{ R | tex(4) }}'
  - title: Translation
    formula: >-
      {% if wt == 'fixed' %}{}^0p = d\,e_{ {{- axt -}} }\ \text{(pre-multiplied: the fixed axis)}{% else %}{}^0p = d\,{}^0R_F\,e_{ {{- axt -}} }\ \text{(post-multiplied: the current axis)}{% endif %}
    result: '= {{ p | tex(4) }}\ \mathrm{m}'
  - title: Angle of the rotation
    formula: '\theta = \operatorname{atan2}\left(\tfrac{1}{2}\|(R - R^T)^\vee\|,\ \tfrac{1}{2}(\operatorname{tr} R - 1)\right)'
    result: '= {{ theta_deg | sig(5) }}{}^\circ'
