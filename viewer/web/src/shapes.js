// three.js geometry of stance's collision shapes: a convex core swept by a ball of
// radius `radius` (collision/include/stance/collision/shape.hpp), drawn exactly for
// points, segments and boxes, and as the hull of the core's vertices swept by a
// sampled sphere for hulls.
import * as THREE from 'three';
import { ConvexGeometry } from 'three/examples/jsm/geometries/ConvexGeometry.js';
import { RoundedBoxGeometry } from 'three/examples/jsm/geometries/RoundedBoxGeometry.js';

function roundedHullPoints(points, radius) {
  const core = points.map(([x, y, z]) => new THREE.Vector3(x, y, z));
  if (radius <= 0) return core;
  const directions = new THREE.IcosahedronGeometry(1, 1).getAttribute('position');
  const swept = [];
  for (const p of core) {
    for (let i = 0; i < directions.count; ++i) {
      swept.push(new THREE.Vector3().fromBufferAttribute(directions, i).multiplyScalar(radius).add(p));
    }
  }
  return swept;
}

export function shapeGeometry(shape) {
  switch (shape.core) {
    case 'point':
      return new THREE.SphereGeometry(shape.radius, 24, 16);
    case 'segment':
      // CapsuleGeometry runs along y; the core segment runs along z.
      return new THREE.CapsuleGeometry(shape.radius, 2 * shape.half_length, 8, 20).rotateX(Math.PI / 2);
    case 'box': {
      const [x, y, z] = shape.half_extents.map((h) => 2 * (h + shape.radius));
      return shape.radius > 0 ? new RoundedBoxGeometry(x, y, z, 3, shape.radius) : new THREE.BoxGeometry(x, y, z);
    }
    case 'hull':
      return new ConvexGeometry(roundedHullPoints(shape.points, shape.radius));
    default:
      throw new Error(`stance viewer: cannot draw a robot shape with core '${shape.core}'`);
  }
}

export function applyPose(object, pose) {
  object.position.set(pose[0], pose[1], pose[2]);
  object.quaternion.set(pose[3], pose[4], pose[5], pose[6]);
}
