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

export class Player {
  constructor(documentRef, view) {
    this.view = view;
    this.slider = documentRef.getElementById('slider');
    this.button = documentRef.getElementById('play');
    this.label = documentRef.getElementById('node-label');
    this.info = documentRef.getElementById('info');
    this.timer = null;
    this.slider.max = String(view.plan.nodes.length - 1);
    this.slider.addEventListener('input', () => this.go(Number(this.slider.value)));
    this.button.addEventListener('click', () => this.toggle());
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

  toggle() {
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
}
