// Entry point of the viewer page. Reads the scene, builds the view and either
// plays the plan interactively or, with #filmstrip=K, draws the filmstrip figure.
// window.stanceViewer lets tests and `stance figures` drive the page.
import { readScene } from './scene.js';
import { PlanView } from './view.js';
import { Player } from './player.js';
import { renderFilmstrip } from './filmstrip.js';
import { coverage } from './coverage.js';

function hashOptions(hash) {
  const options = new URLSearchParams(hash.replace(/^#/, ''));
  const number = (key, fallback) => {
    const value = Number(options.get(key));
    return Number.isFinite(value) && value > 0 ? Math.floor(value) : fallback;
  };
  return {
    filmstrip: options.has('filmstrip') ? number('filmstrip', 5) : 0,
    columns: number('columns', 6),
    tile: [number('tile_width', 320), number('tile_height', 400)],
  };
}

function start() {
  const plan = readScene(document);
  const view = new PlanView(document.getElementById('view'), plan);
  const options = hashOptions(window.location.hash);
  const api = { nodeCount: plan.nodes.length, scenario: plan.scenario, ready: false };
  window.stanceViewer = api;
  if (options.filmstrip > 0) {
    document.body.classList.add('filmstrip');
    api.filmstrip = renderFilmstrip(document, view, options.filmstrip, options.columns, options.tile);
  } else {
    const player = new Player(document, view);
    const resize = () => { view.setSize(window.innerWidth, window.innerHeight); view.render(); };
    window.addEventListener('resize', resize);
    resize();
    player.go(0);
    api.show = (index) => { player.go(index); return api.summary(); };
    api.frameCount = (plan.motion || []).length;
    api.showFrame = (index) => { player.goFrame(index); return api.summary(); };
    api.summary = () => ({
      node: view.index,
      robotMeshes: view.robot.meshes.length,
      environmentObjects: plan.environment.objects.length,
      contacts: plan.nodes[view.index].contacts.length,
      tools: plan.nodes[view.index].tools.length,
      drawCalls: view.renderer.info.render.calls,
      frame: player.frame,
      // Where the first robot shape is drawn (a moving robot moves it).
      firstShape: view.robot.meshes[0].position.toArray(),
    });
    api.coverage = () => coverage(view);
  }
  api.ready = true;
}

start();
