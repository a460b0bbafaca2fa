// Filmstrip mode (PLAN.html#filmstrip=K): every K-th node, and the last, side by
// side in a grid of tiles, each framed on its posture, all drawn by the one
// renderer into the one canvas (scissored viewports), as in the paper's Figs. 5
// and 7. `stance figures` screenshots this page with headless Chromium.
import * as THREE from 'three';
import { sideDirection } from './view.js';

export function filmstripNodes(count, every) {
  const nodes = [];
  for (let i = 0; i < count; i += every) nodes.push(i);
  if (nodes[nodes.length - 1] !== count - 1) nodes.push(count - 1);
  return nodes;
}

export function renderFilmstrip(documentRef, view, every, columns, tileSize) {
  const nodes = filmstripNodes(view.plan.nodes.length, every);
  const cols = Math.min(columns, nodes.length);
  const rows = Math.ceil(nodes.length / cols);
  const [width, height] = tileSize;
  view.setSize(cols * width, rows * height);
  const renderer = view.renderer;
  renderer.setScissorTest(true);
  const camera = new THREE.PerspectiveCamera(35, width / height, 0.02, 200);
  camera.up.set(0, 0, 1);
  nodes.forEach((index, k) => {
    const col = k % cols;
    const row = Math.floor(k / cols);
    const bottom = (rows - 1 - row) * height;  // WebGL viewports count from the bottom
    view.show(index);
    const box = view.robot.bounds().expandByScalar(0.25);
    view.frameBox(box, camera, sideDirection);
    renderer.setViewport(col * width, bottom, width, height);
    renderer.setScissor(col * width, bottom, width, height);
    view.render(camera);
    const label = documentRef.createElement('div');
    label.className = 'label';
    label.textContent = `node ${index}`;
    label.style.left = `${col * width + 6}px`;
    label.style.top = `${row * height + 6}px`;
    documentRef.body.appendChild(label);
  });
  renderer.setScissorTest(false);
  return { nodes, width: cols * width, height: rows * height };
}
