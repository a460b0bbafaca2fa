// The scene written by `stance view` (viewer/src/view_scene_json.cpp), read from the
// page's <script id="stance-scene">. Units: metres, world z up.
//   shapes[i]: {link, core: point|segment|box|hull|half_space, radius (rounding),
//               half_length (segment), half_extents (box core), points (hull core)}
//   environment: {objects: [{name, kind: floor|box, pose, size}],
//                 surfaces: [{name, object, pose, polygon: [[x, y], ...] in the surface frame]}
//   nodes[n]: {id, potential, poses: [pose per shape], com, support: [[x, y]],
//              support_height, contacts: [{robot_surface, environment_surface, created,
//              polygon: [[x, y, z] world]}], tools: [{name, origin, axis}]}
//   motion[k] (optional): {t (s), transition (between nodes transition and +1),
//              poses: [pose per shape], com}
//   pose = [x, y, z, qx, qy, qz, qw]: world from shape frame.
export function readScene(documentRef) {
  const element = documentRef.getElementById('stance-scene');
  if (!element) throw new Error('stance viewer: the page has no scene');
  const scene = JSON.parse(element.textContent);
  if (scene.format !== 'stance-view' || scene.version !== 1) {
    throw new Error(`stance viewer: unsupported scene format ${scene.format} v${scene.version}`);
  }
  if (!Array.isArray(scene.nodes) || scene.nodes.length === 0) throw new Error('stance viewer: the plan has no node');
  return scene;
}
