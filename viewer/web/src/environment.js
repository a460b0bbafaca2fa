// The environment of the plan: the floor (with a metre grid), boxes and the contact
// surfaces on them.
import * as THREE from 'three';
import { applyPose } from './shapes.js';

const boxMaterial = new THREE.MeshStandardMaterial({ color: 0xb08a5a, roughness: 0.8 });
const floorMaterial = new THREE.MeshStandardMaterial({ color: 0xd9dde3, roughness: 1.0 });
const surfaceMaterial = new THREE.LineBasicMaterial({ color: 0x5b6b7c });

// `extent` is the box [min, max] (THREE.Box3) the floor has to cover.
export function buildEnvironment(environment, extent) {
  const group = new THREE.Group();
  group.name = 'environment';
  const centre = extent.getCenter(new THREE.Vector3());
  const size = extent.getSize(new THREE.Vector3());
  // Far wider than the plan so that no view, filmstrip tiles included, sees its edge.
  const floorSize = Math.ceil(Math.max(size.x, size.y) + 30);
  for (const object of environment.objects) {
    if (object.kind === 'floor') {
      const floor = new THREE.Mesh(new THREE.PlaneGeometry(floorSize, floorSize), floorMaterial);
      floor.position.set(Math.round(centre.x), Math.round(centre.y), object.pose[2] - 0.0005);
      floor.name = object.name;
      group.add(floor);
      const grid = new THREE.GridHelper(floorSize, floorSize, 0x9aa3ad, 0xb9c0c8);
      grid.rotation.x = Math.PI / 2;  // GridHelper lies in xz; the floor is xy
      grid.position.copy(floor.position);
      grid.position.z += 0.0002;
      group.add(grid);
    } else {
      const box = new THREE.Mesh(new THREE.BoxGeometry(...object.size), boxMaterial);
      applyPose(box, object.pose);
      box.name = object.name;
      group.add(box);
    }
  }
  const floors = new Set(environment.objects.filter((o) => o.kind === 'floor').map((o) => o.name));
  for (const surface of environment.surfaces) {
    if (floors.has(surface.object)) continue;  // the floor's surface is the floor itself
    const points = surface.polygon.map(([x, y]) => new THREE.Vector3(x, y, 0.001));
    const outline = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(points), surfaceMaterial);
    applyPose(outline, surface.pose);
    outline.name = `surface ${surface.name}`;
    group.add(outline);
  }
  return group;
}
