// Per-node annotations: the active contacts (the one created at this node in
// magenta), the support polygon with the centre of mass above it, and the axis of
// each held tool (the glass of eq. 10).
import * as THREE from 'three';

export const contactColour = 0xf08c00;
export const createdColour = 0xc0187a;
const patch = { side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: -2, polygonOffsetUnits: -4 };
const contactMaterial = new THREE.MeshBasicMaterial({ color: contactColour, ...patch });
const createdMaterial = new THREE.MeshBasicMaterial({ color: createdColour, ...patch });
const supportMaterial = new THREE.MeshBasicMaterial({
  color: 0x2f9e44, side: THREE.DoubleSide, transparent: true, opacity: 0.35, depthWrite: false,
});
const supportEdge = new THREE.LineBasicMaterial({ color: 0x2f9e44 });
// The centre of mass lies inside the robot: drawn through it (no depth test).
const comMaterial = new THREE.MeshBasicMaterial({ color: 0x1c3faa, depthTest: false });
const comLine = new THREE.LineDashedMaterial({ color: 0x1c3faa, dashSize: 0.03, gapSize: 0.02, depthTest: false });
const glassMaterial = new THREE.MeshStandardMaterial({ color: 0x74c0fc, transparent: true, opacity: 0.55 });

// A convex polygon as a triangle fan.
function polygonMesh(points, material) {
  const geometry = new THREE.BufferGeometry().setFromPoints(points);
  const index = [];
  for (let i = 1; i + 1 < points.length; ++i) index.push(0, i, i + 1);
  geometry.setIndex(index);
  return new THREE.Mesh(geometry, material);
}

// The contact patch, grown by 2 cm about its centroid so that a rim shows around
// the link resting on it, and drawn in front of the coplanar faces it touches.
function contactMeshes(contact) {
  const points = contact.polygon.map(([x, y, z]) => new THREE.Vector3(x, y, z));
  const centroid = points.reduce((sum, p) => sum.add(p), new THREE.Vector3()).divideScalar(points.length);
  for (const p of points) {
    const outward = p.clone().sub(centroid);
    p.addScaledVector(outward, 0.02 / Math.max(outward.length(), 1e-6));
  }
  const mesh = polygonMesh(points, contact.created ? createdMaterial : contactMaterial);
  mesh.name = `contact ${contact.robot_surface} on ${contact.environment_surface}`;
  return mesh;
}

function supportMeshes(node, group) {
  if (node.support.length < 3) return;
  const z = node.support_height + 0.003;
  const points = node.support.map(([x, y]) => new THREE.Vector3(x, y, z));
  group.add(polygonMesh(points, supportMaterial));
  group.add(new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(points), supportEdge));
  const [cx, cy, cz] = node.com;
  const com = new THREE.Mesh(new THREE.SphereGeometry(0.025, 16, 12), comMaterial);
  com.position.set(cx, cy, cz);
  com.name = 'centre of mass';
  com.renderOrder = 10;
  group.add(com);
  const drop = new THREE.Line(new THREE.BufferGeometry().setFromPoints(
    [new THREE.Vector3(cx, cy, cz), new THREE.Vector3(cx, cy, z)]), comLine);
  drop.computeLineDistances();
  drop.renderOrder = 10;
  group.add(drop);
  const foot = new THREE.Mesh(new THREE.CircleGeometry(0.02, 20), comMaterial);
  foot.position.set(cx, cy, z + 0.001);
  foot.renderOrder = 10;
  group.add(foot);
}

function toolMeshes(tool, group) {
  const origin = new THREE.Vector3(...tool.origin);
  const axis = new THREE.Vector3(...tool.axis).normalize();
  const arrow = new THREE.ArrowHelper(axis, origin, 0.25, 0xe03131, 0.05, 0.03);
  arrow.name = `tool ${tool.name}`;
  group.add(arrow);
  const glass = new THREE.Mesh(new THREE.CylinderGeometry(0.035, 0.03, 0.12, 20), glassMaterial);
  glass.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis);  // cylinders run along y
  glass.position.copy(origin).addScaledVector(axis, 0.06);
  group.add(glass);
}

export function buildOverlays(node) {
  const group = new THREE.Group();
  group.name = 'overlays';
  for (const contact of node.contacts) if (contact.polygon.length >= 3) group.add(contactMeshes(contact));
  supportMeshes(node, group);
  for (const tool of node.tools) toolMeshes(tool, group);
  return group;
}

export function disposeGroup(group) {
  group.traverse((object) => { if (object.geometry) object.geometry.dispose(); });
}
