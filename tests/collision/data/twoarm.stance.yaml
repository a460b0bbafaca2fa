robot: twoarm
urdf: twoarm.urdf
collision:
  - link: base
    box: {center: [0, 0, 0.1], rpy: [0, 0, 0], size: [0.2, 0.3, 0.4], rounding: 0.01}
  - link: r_upper
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.27], radius: 0.04}
  - link: r_fore
    capsule: {a: [0, 0, -0.02], b: [0, 0, -0.2], radius: 0.035}
  - link: r_tool
    sphere: {center: [0, 0, -0.02], radius: 0.05}
  - link: l_upper
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.27], radius: 0.04}
  - link: l_fore
    convex:
      points: [[0.03, 0.03, 0], [-0.03, 0.03, 0], [0.03, -0.03, 0], [-0.03, -0.03, 0],
               [0.02, 0.02, -0.25], [-0.02, 0.02, -0.25], [0.02, -0.02, -0.25], [-0.02, -0.02, -0.25]]
      rounding: 0.005
self_collision:
  exclude_adjacent: true
  exclude:
    - [base, l_fore]
