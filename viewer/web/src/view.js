// The 3D view: renderer, lights, camera with orbit controls, and the scene of one
// plan node at a time.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildEnvironment } from './environment.js';
import { buildOverlays, disposeGroup } from './overlays.js';
import { RobotMeshes } from './robot.js';

export const background = 0xf4f5f7;
// From the robot's right, in front and above; the filmstrip's tiles look from
// lower, nearly from the side as the paper's figures do, so that the robot shows
// under a table.
export const viewDirection = new THREE.Vector3(0.55, -1.0, 0.45).normalize();
export const sideDirection = new THREE.Vector3(0.3, -1.0, 0.12).normalize();

// Box containing every node's robot and the non-floor environment.
function planExtent(plan, robot, environment) {
  const extent = new THREE.Box3();
  for (const node of plan.nodes) {
    robot.show(node);
    extent.union(robot.bounds());
  }
  environment.traverse((object) => { if (object.isMesh && object.geometry.type === 'BoxGeometry') extent.expandByObject(object); });
  return extent;
}

export class PlanView {
  constructor(container, plan) {
    this.plan = plan;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(background);
    container.appendChild(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, -3, 5);
    this.scene.add(sun);

    this.robot = new RobotMeshes(plan.shapes);
    this.scene.add(this.robot.group);
    const robotOnly = planExtent(plan, this.robot, new THREE.Group());
    this.environment = buildEnvironment(plan.environment, robotOnly);
    this.scene.add(this.environment);
    this.extent = planExtent(plan, this.robot, this.environment);
    this.overlays = null;
    this.index = -1;

    this.camera = new THREE.PerspectiveCamera(40, 1, 0.02, 200);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.render());
    this.frameBox(this.extent);
  }

  setSize(width, height) {
    this.renderer.setSize(width, height, false);
    this.renderer.domElement.style.width = `${width}px`;
    this.renderer.domElement.style.height = `${height}px`;
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
  }

  // Points the camera at a box from `direction`, far enough to see all of it.
  frameBox(box, camera = this.camera, direction = viewDirection) {
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.5);
    const distance = radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
    camera.position.copy(centre).addScaledVector(direction, distance);
    camera.lookAt(centre);
    if (camera === this.camera) {
      this.controls.target.copy(centre);
      this.controls.update();
    }
  }

  show(index) {
    const node = this.plan.nodes[index];
    this.robot.show(node);
    if (this.overlays) {
      this.scene.remove(this.overlays);
      disposeGroup(this.overlays);
    }
    this.overlays = buildOverlays(node);
    this.scene.add(this.overlays);
    this.index = index;
  }

  // A motion frame: the robot's shapes where the frame has them, coloured and overlaid
  // as the node the transition leaves.
  showFrame(frame) {
    if (this.index !== frame.transition) this.show(frame.transition);
    this.robot.showPoses(frame.poses);
  }

  render(camera = this.camera) {
    this.renderer.render(this.scene, camera);
  }
}
