// The robot as its collision shapes, one mesh each, placed per node from the poses
// computed in C++; links in contact take the contact's colour.
import * as THREE from 'three';
import { applyPose, shapeGeometry } from './shapes.js';
import { contactColour, createdColour } from './overlays.js';

const robotColour = 0x8fa3bf;

export class RobotMeshes {
  constructor(shapes) {
    this.group = new THREE.Group();
    this.group.name = 'robot';
    this.meshes = shapes.map((shape) => {
      const mesh = new THREE.Mesh(shapeGeometry(shape),
        new THREE.MeshStandardMaterial({ color: robotColour, roughness: 0.55, metalness: 0.1 }));
      mesh.name = shape.link;
      this.group.add(mesh);
      return mesh;
    });
  }

  show(node) {
    node.poses.forEach((pose, i) => applyPose(this.meshes[i], pose));
    for (const mesh of this.meshes) mesh.material.color.setHex(robotColour);
    for (const contact of node.contacts) {
      for (const s of contact.shapes) this.meshes[s].material.color.setHex(contact.created ? createdColour : contactColour);
    }
    this.group.updateMatrixWorld(true);
  }

  // The shapes at other poses (a motion frame), colours unchanged.
  showPoses(poses) {
    poses.forEach((pose, i) => applyPose(this.meshes[i], pose));
    this.group.updateMatrixWorld(true);
  }

  // World bounding box of the robot at the node shown last.
  bounds() {
    return new THREE.Box3().setFromObject(this.group);
  }
}
