// What is actually on the canvas, for tests: the fraction of pixels that differ
// from the background, and the fractions that change when the robot or the
// environment is hidden (so each is known to be drawn, not merely present).
import { background } from './view.js';

function pixels(view) {
  view.render();
  const gl = view.renderer.getContext();
  const { drawingBufferWidth: w, drawingBufferHeight: h } = gl;
  const out = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, out);
  return out;
}

function differing(a, b) {
  let count = 0;
  for (let i = 0; i < a.length; i += 4) {
    if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 24) ++count;
  }
  return count / (a.length / 4);
}

export function coverage(view) {
  const full = pixels(view);
  const blank = new Uint8Array(full.length);
  for (let i = 0; i < blank.length; i += 4) {
    blank[i] = (background >> 16) & 255;
    blank[i + 1] = (background >> 8) & 255;
    blank[i + 2] = background & 255;
  }
  view.robot.group.visible = false;
  const withoutRobot = pixels(view);
  view.robot.group.visible = true;
  view.environment.visible = false;
  const withoutEnvironment = pixels(view);
  view.environment.visible = true;
  view.render();
  return {
    drawn: differing(full, blank),
    robot: differing(full, withoutRobot),
    environment: differing(full, withoutEnvironment),
  };
}
