// The controls under the view: a slider over the plan's nodes, play/pause (also
// the space bar, and the arrow keys step), and the panel describing the node.
const secondsPerNode = 0.5;

function describe(plan, index) {
  const node = plan.nodes[index];
  const contacts = node.contacts.map((c) =>
    `<li class="${c.created ? 'created' : ''}">${escape(c.robot_surface)} on ${escape(c.environment_surface)}` +
    `${c.created ? ' (new)' : ''}</li>`).join('');
  const tools = node.tools.map((t) => `held: ${escape(t.name)}, axis up ${(t.axis[2]).toFixed(3)}`).join('<br>');
  return `<h1>${escape(plan.scenario)} — node ${index} / ${plan.nodes.length - 1}</h1>` +
    `robot ${escape(plan.robot)}, ${plan.body_fields ? 'with' : 'without'} body fields, ` +
    `${plan.nodes_generated} nodes generated in ${plan.seconds.toFixed(1)} s<br>` +
    `tree node ${node.id}, potential ${node.potential.toFixed(3)}<ul>${contacts}</ul>${tools}` +
    '<div class="legend"><span style="background:#f08c00"></span>contact' +
    '<span style="background:#c0187a"></span>new contact<span style="background:#2f9e44"></span>support' +
    '<span style="background:#1c3faa"></span>CoM</div>';
}

function escape(text) {
  return String(text).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}

// Motion playback speed: the quasi-static motion is slow, so it plays faster than real time.
export const motionSpeedUp = 4;

export class Player {
  constructor(documentRef, view) {
    this.view = view;
    this.slider = documentRef.getElementById('slider');
    this.button = documentRef.getElementById('play');
    this.label = documentRef.getElementById('node-label');
    this.info = documentRef.getElementById('info');
    this.time = documentRef.getElementById('time');
    this.motionButton = documentRef.getElementById('play-motion');
    this.timeLabel = documentRef.getElementById('time-label');
    this.timer = null;
    this.motionTimer = null;
    this.frame = -1;
    this.slider.max = String(view.plan.nodes.length - 1);
    this.slider.addEventListener('input', () => this.go(Number(this.slider.value)));
    this.button.addEventListener('click', () => this.toggle());
    const motion = view.plan.motion || [];
    if (motion.length > 0) {
      documentRef.getElementById('motion-bar').hidden = false;
      this.time.max = String(motion.length - 1);
      this.time.addEventListener('input', () => this.goFrame(Number(this.time.value)));
      this.motionButton.addEventListener('click', () => this.toggleMotion(motion));
    }
    documentRef.addEventListener('keydown', (event) => {
      if (event.key === ' ') { this.toggle(); event.preventDefault(); }
      if (event.key === 'ArrowRight') this.go(Math.min(view.index + 1, view.plan.nodes.length - 1));
      if (event.key === 'ArrowLeft') this.go(Math.max(view.index - 1, 0));
    });
  }

  go(index) {
    this.view.show(index);
    this.view.render();
    this.slider.value = String(index);
    this.label.textContent = `node ${index} / ${this.view.plan.nodes.length - 1}`;
    this.info.innerHTML = describe(this.view.plan, index);
  }

  // A frame of the motion: the robot as it moves, with the overlays of the node it leaves.
  goFrame(index) {
    const frame = this.view.plan.motion[index];
    this.view.showFrame(frame);
    this.view.render();
    this.frame = index;
    this.time.value = String(index);
    this.slider.value = String(frame.transition);
    const total = this.view.plan.motion[this.view.plan.motion.length - 1].t;
    this.timeLabel.textContent = `t ${frame.t.toFixed(2)} / ${total.toFixed(2)} s`;
    this.label.textContent = `node ${frame.transition} -> ${frame.transition + 1}`;
    this.info.innerHTML = describe(this.view.plan, frame.transition);
  }

  toggle() {
    if (this.motionTimer !== null) this.toggleMotion(this.view.plan.motion);
    if (this.timer !== null) {
      clearInterval(this.timer);
      this.timer = null;
      this.button.textContent = 'Play';
      return;
    }
    if (this.view.index >= this.view.plan.nodes.length - 1) this.go(0);
    this.button.textContent = 'Pause';
    this.timer = setInterval(() => {
      const next = this.view.index + 1;
      if (next >= this.view.plan.nodes.length) this.toggle();
      else this.go(next);
    }, secondsPerNode * 1000);
  }

  // Plays the motion in time (motionSpeedUp times faster), from the frame shown.
  toggleMotion(motion) {
    if (this.motionTimer !== null) {
      clearInterval(this.motionTimer);
      this.motionTimer = null;
      this.motionButton.textContent = 'Play motion';
      return;
    }
    if (this.timer !== null) this.toggle();
    if (this.frame < 0 || this.frame >= motion.length - 1) this.goFrame(0);
    this.motionButton.textContent = 'Pause motion';
    const started = performance.now() - (motion[this.frame].t / motionSpeedUp) * 1000;
    this.motionTimer = setInterval(() => {
      const t = ((performance.now() - started) / 1000) * motionSpeedUp;
      let next = this.frame;
      while (next + 1 < motion.length && motion[next + 1].t <= t) ++next;
      if (next !== this.frame) this.goFrame(next);
      if (next >= motion.length - 1) this.toggleMotion(motion);
    }, 40);
  }
}
