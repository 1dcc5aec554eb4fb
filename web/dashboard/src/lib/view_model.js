// What the 3D view draws, from the roles signals declare (docs/protocol.md, "Roles"): a pose
// (homogeneous) as a frame, the CoM (a 3-vector) as a marker with its ground projection, and a
// target as a fainter frame (homogeneous) or a point (vector). Signals as Catalog.signals()
// gives them: {path, direction, type, time, roles}.

export function drawable(signals) {
  const out = [];
  for (const s of signals) {
    const roles = s.roles || [];
    // An output nothing needs is never computed: drawn, it would sit at the origin.
    if (s.direction === 'out' && s.time === null) continue;
    if (roles.includes('pose') && s.type === 'homogeneous') out.push({path: s.path, kind: 'pose'});
    if (roles.includes('com') && s.type === 'vector') out.push({path: s.path, kind: 'com'});
    if (roles.includes('target') && s.type === 'homogeneous') out.push({path: s.path, kind: 'target-frame'});
    if (roles.includes('target') && s.type === 'vector') out.push({path: s.path, kind: 'target-point'});
  }
  return out;
}
