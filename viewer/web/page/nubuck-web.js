// A browser student of a Nubuck lecture. The server (viewer/web/lecture_web_server.cpp)
// sends the lecture's snapshots and numbered updates as JSON (proto/PROTOCOL.md,
// "Browsers"); this page keeps a read-only copy of the presenter's world, draws it with
// three.js and follows the presenter's camera. It never sends anything but its hello (the
// secret of its link) and requests for a fresh snapshot.
//
// For tests and benchmarks the page reports on `window.nubuck`: its state, the lecture's
// number and its position in the stream, element counts, and when each update was applied
// and shown (milliseconds since the epoch).
(function () {
  'use strict';

  const SILENCE_RESYNC_MS = 5000;  // heartbeats come about once a second
  const MAX_BUFFERED = 50000;      // updates kept while waiting for a snapshot
  const MAX_LABELS = 5000;         // labels drawn per frame
  const REPORT_KEEP = 4096;        // applied/shown times kept per update number

  // --- The world: meshes and texts keyed by "owner/id", as the presenter holds them. ---

  const DEFAULT_MESH = {
    name: '', render_mode: 7, opacity: 1, visible: true,
    world_position: { x: 0, y: 0, z: 0 }, world_scale: { x: 1, y: 1, z: 1 },
    default_vertex_color: { r: 0.10, g: 0.10, b: 0.10, a: 1 },
    default_edge_color: { r: 0.20, g: 0.20, b: 0.25, a: 1 },
    default_face_color: { r: 0.70, g: 0.75, b: 0.85, a: 1 },
    default_vertex_size: 8, default_edge_width: 1.5, element_style: 'ELEMENT_STYLE_UNSPECIFIED',
  };
  const DEFAULT_TEXT = {
    text: '', world_position: { x: 0, y: 0, z: 0 }, color: { r: 0, g: 0, b: 0, a: 1 },
    size: 0.1, visible: true,
  };

  const world = { meshes: new Map(), texts: new Map(), clients: new Map() };

  function keyOf(owner, id) { return String(owner || '0') + '/' + String(id || 0); }

  function num(v, fallback) { return v === undefined ? fallback : Number(v); }

  function mergeProperties(target, update) {
    for (const name of Object.keys(update || {})) target[name] = update[name];
  }

  function newMesh(owner, id, properties) {
    const props = JSON.parse(JSON.stringify(DEFAULT_MESH));
    mergeProperties(props, properties);
    return {
      owner: String(owner), id: id, props: props,
      vertices: new Map(),  // id -> {p: [x, y, z], color, size, visible, label}
      edges: new Map(),     // id -> {u, v, color, size, visible, label}
      faces: new Map(),     // id -> {cycle: [...], color, visible, label}
      edgeOfPair: new Map(),  // "min,max" -> edge id
      full: true,           // rebuild the drawing
      moved: new Set(),     // vertices moved since the last drawing
      drawing: null,
    };
  }

  function pairKey(u, v) { return u < v ? u + ',' + v : v + ',' + u; }

  function rgbaOf(value) {
    const v = Number(value) >>> 0;
    return [(v >>> 24) / 255, ((v >>> 16) & 255) / 255, ((v >>> 8) & 255) / 255, (v & 255) / 255];
  }

  function elementsOf(mesh, kind) {
    if (kind === 'ELEMENT_KIND_VERTEX') return mesh.vertices;
    if (kind === 'ELEMENT_KIND_EDGE') return mesh.edges;
    if (kind === 'ELEMENT_KIND_FACE') return mesh.faces;
    throw new Error('unknown element kind ' + kind);
  }

  function removeEdge(mesh, id) {
    const e = mesh.edges.get(id);
    if (!e) return;
    mesh.edges.delete(id);
    if (mesh.edgeOfPair.get(pairKey(e.u, e.v)) === id) mesh.edgeOfPair.delete(pairKey(e.u, e.v));
  }

  function addEdge(mesh, id, u, v) {
    if (!mesh.vertices.has(u) || !mesh.vertices.has(v)) throw new Error('edge ' + id + ' of unknown vertices');
    mesh.edges.set(id, { u: u, v: v, color: null, size: null, visible: true, label: '' });
    mesh.edgeOfPair.set(pairKey(u, v), id);
  }

  // A GraphDiff, in the protocol's order: reset, removals, additions, moves, attributes.
  function applyGraphDiff(mesh, d) {
    if (d.reset) {
      mesh.vertices.clear(); mesh.edges.clear(); mesh.faces.clear(); mesh.edgeOfPair.clear();
    }
    for (const id of d.removed_faces || []) mesh.faces.delete(id);
    const removedEdges = new Set(d.removed_edges || []);
    const removedVertices = new Set(d.removed_vertices || []);
    if (removedVertices.size > 0) {
      for (const [id, e] of mesh.edges) {
        if (removedVertices.has(e.u) || removedVertices.has(e.v)) removedEdges.add(id);
      }
    }
    if (removedEdges.size > 0 || removedVertices.size > 0) {
      const gone = new Set();
      for (const id of removedEdges) {
        const e = mesh.edges.get(id);
        if (e) gone.add(pairKey(e.u, e.v));
      }
      for (const [id, f] of mesh.faces) {
        const c = f.cycle;
        for (let i = 0; i < c.length; ++i) {
          if (removedVertices.has(c[i]) || gone.has(pairKey(c[i], c[(i + 1) % c.length]))) {
            mesh.faces.delete(id);
            break;
          }
        }
      }
      for (const id of removedEdges) removeEdge(mesh, id);
      for (const id of removedVertices) mesh.vertices.delete(id);
    }
    const av = d.added_vertices;
    if (av && av.positions) {
      const n = av.positions.length / 3;
      for (let i = 0; i < n; ++i) {
        const id = av.ids && av.ids.length ? av.ids[i] : num(av.first_id, 0) + i;
        mesh.vertices.set(id, {
          p: [av.positions[3 * i], av.positions[3 * i + 1], av.positions[3 * i + 2]],
          color: null, size: null, visible: true, label: '',
        });
      }
    }
    const ae = d.added_edges;
    if (ae && ae.endpoints) {
      for (let i = 0; i < ae.endpoints.length / 2; ++i) {
        const id = ae.ids && ae.ids.length ? ae.ids[i] : num(ae.first_id, 0) + i;
        addEdge(mesh, id, ae.endpoints[2 * i], ae.endpoints[2 * i + 1]);
      }
    }
    const af = d.added_faces;
    if (af && af.vertex_ids) {
      const uniform = num(af.uniform_size, 0);
      let at = 0, implicit = num(af.first_implicit_edge_id, 0), face = 0;
      while (at < af.vertex_ids.length) {
        const size = uniform > 0 ? uniform : af.sizes[face];
        if (!(size >= 3)) throw new Error('a face of fewer than 3 vertices');
        const cycle = af.vertex_ids.slice(at, at + size);
        if (cycle.length !== size) throw new Error('a face cut short');
        at += size;
        for (let i = 0; i < size; ++i) {
          const u = cycle[i], v = cycle[(i + 1) % size];
          if (!mesh.edgeOfPair.has(pairKey(u, v))) addEdge(mesh, implicit++, u, v);
        }
        const id = af.ids && af.ids.length ? af.ids[face] : num(af.first_id, 0) + face;
        mesh.faces.set(id, { cycle: cycle, color: null, visible: true, label: '' });
        ++face;
      }
    }
    const mv = d.moved_vertices;
    let topology = d.reset || removedEdges.size || removedVertices.size || (d.removed_faces || []).length ||
        (av && av.positions) || (ae && ae.endpoints) || (af && af.vertex_ids);
    if (mv && mv.ids) {
      for (let i = 0; i < mv.ids.length; ++i) {
        const v = mesh.vertices.get(mv.ids[i]);
        if (!v) throw new Error('move of unknown vertex ' + mv.ids[i]);
        v.p = [mv.positions[3 * i], mv.positions[3 * i + 1], mv.positions[3 * i + 2]];
        mesh.moved.add(mv.ids[i]);
      }
    }
    for (const c of d.colors || []) {
      const elements = elementsOf(mesh, c.kind);
      (c.ids || []).forEach((id, i) => { const e = elements.get(id); if (e) e.color = rgbaOf(c.rgba[i]); });
      topology = true;
    }
    for (const s of d.sizes || []) {
      const elements = elementsOf(mesh, s.kind);
      (s.ids || []).forEach((id, i) => { const e = elements.get(id); if (e) e.size = Number(s.values[i]); });
      topology = true;
    }
    for (const f of d.flags || []) {
      if (f.flag !== 'ELEMENT_FLAG_VISIBLE') continue;  // masking changes no drawing
      const elements = elementsOf(mesh, f.kind);
      for (const id of f.set_ids || []) { const e = elements.get(id); if (e) e.visible = true; }
      for (const id of f.cleared_ids || []) { const e = elements.get(id); if (e) e.visible = false; }
      topology = true;
    }
    for (const l of d.labels || []) {
      const elements = elementsOf(mesh, l.kind);
      (l.ids || []).forEach((id, i) => { const e = elements.get(id); if (e) e.label = l.labels[i] || ''; });
    }
    if (topology) mesh.full = true;
  }

  function meshFor(owner, id) {
    const mesh = world.meshes.get(keyOf(owner, id));
    if (!mesh) throw new Error('unknown mesh ' + keyOf(owner, id));
    return mesh;
  }

  function destroy(key, kind) {
    if (kind === 'ENTITY_KIND_TEXT') { world.texts.delete(key); return; }
    const mesh = world.meshes.get(key);
    if (mesh) { view.forget(mesh); world.meshes.delete(key); }
  }

  // One world body of an update (an Envelope as the presenter applied it).
  function applyWorld(owner, body) {
    if (body.create_mesh) {
      const c = body.create_mesh;
      const mesh = newMesh(owner, num(c.mesh, 0), c.properties);
      destroy(keyOf(owner, c.mesh));
      world.meshes.set(keyOf(owner, c.mesh), mesh);
    } else if (body.create_text) {
      const t = JSON.parse(JSON.stringify(DEFAULT_TEXT));
      mergeProperties(t, body.create_text.properties);
      world.texts.set(keyOf(owner, body.create_text.text), t);
    } else if (body.destroy_entity) {
      const e = body.destroy_entity.entity || {};
      destroy(keyOf(owner, e.id), e.kind);
    } else if (body.set_mesh_properties) {
      const mesh = meshFor(owner, body.set_mesh_properties.mesh);
      mergeProperties(mesh.props, body.set_mesh_properties.properties);
      mesh.full = true;
    } else if (body.set_text_properties) {
      const t = world.texts.get(keyOf(owner, body.set_text_properties.text));
      if (!t) throw new Error('unknown text');
      mergeProperties(t, body.set_text_properties.properties);
    } else if (body.apply_transformation) {
      const mesh = meshFor(owner, body.apply_transformation.mesh);
      const p = mesh.props.world_position, s = mesh.props.world_scale;
      for (const v of mesh.vertices.values()) {
        v.p = [v.p[0] * num(s.x, 0) + num(p.x, 0), v.p[1] * num(s.y, 0) + num(p.y, 0),
               v.p[2] * num(s.z, 0) + num(p.z, 0)];
      }
      mesh.props.world_position = { x: 0, y: 0, z: 0 };
      mesh.props.world_scale = { x: 1, y: 1, z: 1 };
      mesh.full = true;
    } else if (body.graph_diff) {
      const d = body.graph_diff;
      applyGraphDiff(meshFor(d.owner && d.owner !== '0' ? d.owner : owner, d.mesh), d);
    } else {
      throw new Error('a world change this page does not know: ' + Object.keys(body).join(','));
    }
  }

  function clearWorld() {
    for (const mesh of world.meshes.values()) view.forget(mesh);
    world.meshes.clear(); world.texts.clear(); world.clients.clear();
  }

  function loadSnapshot(s) {
    clearWorld();
    for (const c of s.clients || []) world.clients.set(String(c.instance), c);
    const w = s.world || {};
    for (const m of w.meshes || []) {
      const mesh = newMesh(m.owner || '0', num(m.mesh, 0), m.properties);
      world.meshes.set(keyOf(m.owner, m.mesh), mesh);
      if (m.graph) applyGraphDiff(mesh, m.graph);
    }
    for (const t of w.texts || []) {
      const text = JSON.parse(JSON.stringify(DEFAULT_TEXT));
      mergeProperties(text, t.properties);
      world.texts.set(keyOf(t.owner, t.text), text);
    }
  }

  // --- The drawing (three.js). ---

  const container = document.getElementById('view');
  const overlay = document.getElementById('overlay');
  const ink = overlay.getContext('2d');
  const renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true, preserveDrawingBuffer: true });
  renderer.setClearColor(0x000000, 0);
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  const perspective = new THREE.PerspectiveCamera(45, 1, 0.01, 1000);
  const orthographic = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.01, 1000);
  // The viewer's lights (render/frame_look.h): three directional lights fixed to the eye,
  // carried by whichever camera is in use.
  const lights = new THREE.Group();
  lights.add(new THREE.AmbientLight(new THREE.Color(0.16, 0.16, 0.16)));
  for (const [d, c] of [[[-0.40, 0.60, 0.70], 0.62], [[0.65, 0.15, 0.55], 0.32], [[0.05, -0.75, 0.35], 0.18]]) {
    const light = new THREE.DirectionalLight(new THREE.Color(c, c, c), 1);
    light.position.set(d[0], d[1], d[2]);
    light.target.position.set(0, 0, 0);
    lights.add(light);
    lights.add(light.target);
  }
  function useCamera(camera) {
    if (lights.parent === camera) return;
    scene.remove(perspective);
    scene.remove(orthographic);
    camera.add(lights);
    scene.add(camera);
  }
  useCamera(perspective);

  const pointsMaterialShaders = {
    vertexShader: [
      'attribute vec3 vcolor;', 'attribute float vsize;', 'uniform float pixelRatio;',
      'uniform float worldUnits;', 'uniform float projScale;', 'varying vec3 vColor;',
      'void main() {', '  vColor = vcolor;', '  vec4 mv = modelViewMatrix * vec4(position, 1.0);',
      '  gl_Position = projectionMatrix * mv;',
      '  float px = worldUnits > 0.5 ? vsize * projScale / max(-mv.z, 1e-6) : vsize;',
      '  gl_PointSize = max(px * pixelRatio, 1.0);', '}'].join('\n'),
    fragmentShader: [
      'uniform float opacity;', 'varying vec3 vColor;', 'void main() {',
      '  vec2 d = gl_PointCoord - vec2(0.5);', '  if (dot(d, d) > 0.25) discard;',
      '  gl_FragColor = vec4(vColor, opacity);', '}'].join('\n'),
  };

  const view = {
    camera: perspective,
    presenterCamera: null,
    following: true,
    needsRender: true,
    controls: null,
    controlsUp: null,
    forget(mesh) {
      if (mesh.drawing) { scene.remove(mesh.drawing.group); disposeDrawing(mesh.drawing); mesh.drawing = null; }
    },
  };

  function disposeDrawing(d) {
    for (const o of [d.faces, d.edges, d.points]) {
      if (o) { o.geometry.dispose(); o.material.dispose(); }
    }
  }

  function colorOf(c) { return [num(c.r, 0), num(c.g, 0), num(c.b, 0), num(c.a, 0)]; }

  function pushSlot(map, id, slot) {
    const list = map.get(id);
    if (list) list.push(slot); else map.set(id, [slot]);
  }

  // Rebuilds one mesh's three.js objects from its graph.
  function buildDrawing(mesh) {
    view.forget(mesh);
    const props = mesh.props;
    const group = new THREE.Group();
    const wp = props.world_position || {}, ws = props.world_scale || {};
    group.position.set(num(wp.x, 0), num(wp.y, 0), num(wp.z, 0));
    group.scale.set(num(ws.x, 0), num(ws.y, 0), num(ws.z, 0));
    group.visible = props.visible !== false;
    const opacity = num(props.opacity, 1);
    const transparent = opacity < 1;
    const mode = num(props.render_mode, 7);
    const drawing = { group: group, faces: null, edges: null, points: null,
                      faceCorners: new Map(), edgeSlots: new Map(), pointSlot: new Map() };
    if ((mode & 4) && mesh.faces.size > 0) {
      const base = colorOf(props.default_face_color);
      let triangles = 0;
      for (const f of mesh.faces.values()) if (f.visible) triangles += f.cycle.length - 2;
      const pos = new Float32Array(triangles * 9), col = new Float32Array(triangles * 9);
      let t = 0;
      for (const f of mesh.faces.values()) {
        if (!f.visible) continue;
        const c = f.color || base, cyc = f.cycle;
        for (let i = 1; i + 1 < cyc.length; ++i) {
          const corners = [cyc[0], cyc[i], cyc[i + 1]];
          for (let k = 0; k < 3; ++k) {
            const v = mesh.vertices.get(corners[k]);
            const at = (3 * t + k) * 3;
            pos[at] = v.p[0]; pos[at + 1] = v.p[1]; pos[at + 2] = v.p[2];
            col[at] = c[0]; col[at + 1] = c[1]; col[at + 2] = c[2];
            pushSlot(drawing.faceCorners, corners[k], 3 * t + k);
          }
          ++t;
        }
      }
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
      g.setAttribute('color', new THREE.BufferAttribute(col, 3));
      g.setAttribute('normal', new THREE.BufferAttribute(new Float32Array(triangles * 9), 3));
      flatNormals(g, null);
      const m = new THREE.MeshLambertMaterial({
        vertexColors: THREE.VertexColors, side: THREE.DoubleSide, transparent: transparent,
        opacity: opacity, depthWrite: !transparent,
        polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
      });
      drawing.faces = new THREE.Mesh(g, m);
      drawing.faces.frustumCulled = false;
      group.add(drawing.faces);
    }
    if ((mode & 2) && mesh.edges.size > 0) {
      const base = colorOf(props.default_edge_color);
      const visible = [];
      for (const [id, e] of mesh.edges) if (e.visible) visible.push([id, e]);
      const pos = new Float32Array(visible.length * 6), col = new Float32Array(visible.length * 6);
      visible.forEach(([id, e], i) => {
        const c = e.color || base;
        const ends = [e.u, e.v];
        for (let k = 0; k < 2; ++k) {
          const p = mesh.vertices.get(ends[k]).p, at = (2 * i + k) * 3;
          pos[at] = p[0]; pos[at + 1] = p[1]; pos[at + 2] = p[2];
          col[at] = c[0]; col[at + 1] = c[1]; col[at + 2] = c[2];
          pushSlot(drawing.edgeSlots, ends[k], 2 * i + k);
        }
      });
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
      g.setAttribute('color', new THREE.BufferAttribute(col, 3));
      const m = new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors, transparent: transparent, opacity: opacity });
      drawing.edges = new THREE.LineSegments(g, m);
      drawing.edges.frustumCulled = false;
      group.add(drawing.edges);
    }
    if ((mode & 1) && mesh.vertices.size > 0) {
      const base = colorOf(props.default_vertex_color), size = num(props.default_vertex_size, 8);
      const visible = [];
      for (const [id, v] of mesh.vertices) if (v.visible) visible.push([id, v]);
      const pos = new Float32Array(visible.length * 3), col = new Float32Array(visible.length * 3);
      const sizes = new Float32Array(visible.length);
      visible.forEach(([id, v], i) => {
        const c = v.color || base;
        pos[3 * i] = v.p[0]; pos[3 * i + 1] = v.p[1]; pos[3 * i + 2] = v.p[2];
        col[3 * i] = c[0]; col[3 * i + 1] = c[1]; col[3 * i + 2] = c[2];
        sizes[i] = v.size !== null ? v.size : size;
        drawing.pointSlot.set(id, i);
      });
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
      g.setAttribute('vcolor', new THREE.BufferAttribute(col, 3));
      g.setAttribute('vsize', new THREE.BufferAttribute(sizes, 1));
      const m = new THREE.ShaderMaterial({
        uniforms: {
          opacity: { value: opacity }, pixelRatio: { value: renderer.getPixelRatio() },
          worldUnits: { value: props.element_style === 'ELEMENT_STYLE_IMPOSTORS' ? 1 : 0 },
          projScale: { value: 1 },
        },
        vertexShader: pointsMaterialShaders.vertexShader,
        fragmentShader: pointsMaterialShaders.fragmentShader,
        transparent: transparent,
      });
      drawing.points = new THREE.Points(g, m);
      drawing.points.frustumCulled = false;
      group.add(drawing.points);
    }
    scene.add(group);
    mesh.drawing = drawing;
    mesh.full = false;
    mesh.moved.clear();
  }

  // Flat normals for the triangles of `g` (all of them, or those in `which`).
  function flatNormals(g, which) {
    const p = g.attributes.position.array, n = g.attributes.normal.array;
    const a = new THREE.Vector3(), b = new THREE.Vector3(), c = new THREE.Vector3();
    const each = (t) => {
      const i = t * 9;
      a.set(p[i], p[i + 1], p[i + 2]); b.set(p[i + 3], p[i + 4], p[i + 5]); c.set(p[i + 6], p[i + 7], p[i + 8]);
      b.sub(a); c.sub(a); b.cross(c).normalize();
      for (let k = 0; k < 3; ++k) { n[i + 3 * k] = b.x; n[i + 3 * k + 1] = b.y; n[i + 3 * k + 2] = b.z; }
    };
    if (which) which.forEach(each); else for (let t = 0; t < p.length / 9; ++t) each(t);
    g.attributes.normal.needsUpdate = true;
  }

  // Moves only: patches the positions in place (a one-vertex move stays O(its degree)).
  function patchMoves(mesh) {
    const d = mesh.drawing;
    const triangles = new Set();
    for (const id of mesh.moved) {
      const p = mesh.vertices.get(id).p;
      if (d.faces) {
        const arr = d.faces.geometry.attributes.position.array;
        for (const corner of d.faceCorners.get(id) || []) {
          arr.set(p, corner * 3);
          triangles.add(Math.floor(corner / 3));
        }
      }
      if (d.edges) {
        const arr = d.edges.geometry.attributes.position.array;
        for (const slot of d.edgeSlots.get(id) || []) arr.set(p, slot * 3);
      }
      if (d.points && d.pointSlot.has(id)) d.points.geometry.attributes.position.array.set(p, d.pointSlot.get(id) * 3);
    }
    if (d.faces) { d.faces.geometry.attributes.position.needsUpdate = true; flatNormals(d.faces.geometry, triangles); }
    if (d.edges) d.edges.geometry.attributes.position.needsUpdate = true;
    if (d.points) d.points.geometry.attributes.position.needsUpdate = true;
    mesh.moved.clear();
  }

  function sceneRadius() {
    let r = 1;
    const c = view.presenterCamera;
    const target = c ? vec(c.target) : new THREE.Vector3();
    for (const mesh of world.meshes.values()) {
      for (const v of mesh.vertices.values()) {
        const dx = v.p[0] - target.x, dy = v.p[1] - target.y, dz = v.p[2] - target.z;
        r = Math.max(r, Math.sqrt(dx * dx + dy * dy + dz * dz));
      }
    }
    return r;
  }

  function vec(v) { v = v || {}; return new THREE.Vector3(num(v.x, 0), num(v.y, 0), num(v.z, 0)); }

  let radius = 1;

  function resize() {
    const w = window.innerWidth, h = window.innerHeight;
    renderer.setSize(w, h);
    overlay.width = w * (window.devicePixelRatio || 1);
    overlay.height = h * (window.devicePixelRatio || 1);
    overlay.style.width = w + 'px';
    overlay.style.height = h + 'px';
    view.needsRender = true;
  }
  window.addEventListener('resize', resize);
  resize();

  function setProjection() {
    const w = window.innerWidth, h = Math.max(window.innerHeight, 1);
    const c = view.presenterCamera;
    const fov = c ? num(c.fov_y_degrees, 45) : 45;
    const ortho = !!(c && c.orthographic);
    const camera = ortho ? orthographic : perspective;
    const target = view.controls ? view.controls.target : (c ? vec(c.target) : new THREE.Vector3());
    const distance = Math.max(camera.position.distanceTo(target), 1e-6);
    const near = Math.max(distance - 4 * radius, distance * 1e-3), far = distance + 4 * radius;
    if (ortho) {
      const half = distance * Math.tan(fov * Math.PI / 360);
      orthographic.left = -half * w / h; orthographic.right = half * w / h;
      orthographic.top = half; orthographic.bottom = -half;
    } else {
      perspective.fov = fov;
      perspective.aspect = w / h;
    }
    camera.near = near; camera.far = far;
    camera.updateProjectionMatrix();
    useCamera(camera);
    view.camera = camera;
    return camera;
  }

  function makeControls(camera) {
    if (view.controls) view.controls.dispose();
    view.controls = new THREE.OrbitControls(camera, renderer.domElement);
    view.controlsUp = camera.up.clone();
    view.controls.addEventListener('start', () => { setFollowing(false); });
    view.controls.addEventListener('change', () => { view.needsRender = true; });
  }

  // Puts the camera where the presenter's is.
  function snapToPresenter() {
    const c = view.presenterCamera;
    if (!c) return;
    const camera = c.orthographic ? orthographic : perspective;
    camera.position.copy(vec(c.eye));
    camera.up.copy(vec(c.up).normalize());
    camera.lookAt(vec(c.target));
    if (!view.controls || view.controls.object !== camera || !view.controlsUp.equals(camera.up)) makeControls(camera);
    view.controls.target.copy(vec(c.target));
    view.needsRender = true;
  }

  const followBox = document.getElementById('follow');
  function setFollowing(on) {
    view.following = on;
    followBox.checked = on;
    if (on) snapToPresenter();
    report.following = on;
  }
  followBox.addEventListener('change', () => setFollowing(followBox.checked));

  function presenterCameraChanged(c) {
    view.presenterCamera = c;
    if (view.following || !view.controls) snapToPresenter();
    view.needsRender = true;
  }

  let pointer = null;  // the presenter's cursor, [0, 1] from the top left

  function project(p, matrix, w, h) {
    const v = new THREE.Vector3(p[0], p[1], p[2]).applyMatrix4(matrix).project(view.camera);
    if (v.z < -1 || v.z > 1) return null;
    return [(v.x + 1) / 2 * w, (1 - v.y) / 2 * h];
  }

  // Labels, texts and the presenter's pointer, on a 2-D canvas over the view.
  function drawOverlay() {
    const ratio = window.devicePixelRatio || 1;
    const w = overlay.width, h = overlay.height;
    ink.clearRect(0, 0, w, h);
    ink.textBaseline = 'middle';
    let drawn = 0;
    for (const mesh of world.meshes.values()) {
      if (mesh.props.visible === false || num(mesh.props.render_mode, 7) === 0) continue;
      const matrix = mesh.drawing ? mesh.drawing.group.matrixWorld : new THREE.Matrix4();
      ink.font = (12 * ratio) + 'px sans-serif';
      ink.fillStyle = '#000';
      const put = (p, text) => {
        if (!text || drawn >= MAX_LABELS) return;
        const at = project(p, matrix, w, h);
        if (!at) return;
        ink.fillText(text.split('\n')[0], at[0] + 6 * ratio, at[1]);
        ++drawn;
      };
      for (const v of mesh.vertices.values()) if (v.label && v.visible) put(v.p, v.label);
      for (const e of mesh.edges.values()) {
        if (!e.label || !e.visible) continue;
        const a = mesh.vertices.get(e.u).p, b = mesh.vertices.get(e.v).p;
        put([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2], e.label);
      }
      for (const f of mesh.faces.values()) {
        if (!f.label || !f.visible) continue;
        const c = [0, 0, 0];
        for (const id of f.cycle) { const p = mesh.vertices.get(id).p; c[0] += p[0]; c[1] += p[1]; c[2] += p[2]; }
        put(c.map((x) => x / f.cycle.length), f.label);
      }
    }
    const identity = new THREE.Matrix4();
    for (const t of world.texts.values()) {
      if (t.visible === false || !t.text) continue;
      const p = t.world_position || {};
      const at = project([num(p.x, 0), num(p.y, 0), num(p.z, 0)], identity, w, h);
      if (!at) continue;
      // `size` is the text's height in world units.
      const distance = Math.max(view.camera.position.distanceTo(vec(p)), 1e-6);
      const fov = view.presenterCamera ? num(view.presenterCamera.fov_y_degrees, 45) : 45;
      const px = num(t.size, 0.1) / (2 * distance * Math.tan(fov * Math.PI / 360)) * h;
      const c = colorOf(t.color || {});
      ink.font = Math.max(4, Math.min(px, 400)) + 'px sans-serif';
      ink.fillStyle = 'rgba(' + [c[0] * 255, c[1] * 255, c[2] * 255, c[3]].join(',') + ')';
      ink.fillText(String(t.text).split('\n')[0], at[0], at[1]);
    }
    if (pointer && pointer.inside) {
      ink.fillStyle = 'rgba(230, 30, 30, 0.85)';
      ink.beginPath();
      ink.arc(num(pointer.x, 0) * w, num(pointer.y, 0) * h, 6 * ratio, 0, 2 * Math.PI);
      ink.fill();
    }
  }

  let pendingShown = [];

  function frame() {
    requestAnimationFrame(frame);
    let topology = false;
    for (const mesh of world.meshes.values()) {
      if (mesh.full) { buildDrawing(mesh); topology = true; view.needsRender = true; }
      else if (mesh.moved.size > 0) { patchMoves(mesh); view.needsRender = true; }
    }
    if (!view.needsRender) return;
    view.needsRender = false;
    if (topology) radius = sceneRadius();
    const camera = setProjection();
    for (const mesh of world.meshes.values()) {
      if (mesh.drawing && mesh.drawing.points) {
        const fov = view.presenterCamera ? num(view.presenterCamera.fov_y_degrees, 45) : 45;
        mesh.drawing.points.material.uniforms.projScale.value =
            window.innerHeight / (2 * Math.tan(fov * Math.PI / 360));
      }
    }
    renderer.render(scene, camera);
    drawOverlay();
    const now = performance.timeOrigin + performance.now();
    for (const seq of pendingShown) remember(report.shownAt, seq, now);
    pendingShown = [];
  }
  requestAnimationFrame(frame);

  // --- The stream: hello, snapshot, then the updates after it (the Clone pattern). ---

  const report = {
    state: 'connecting', lecture: '0', sequence: 0, presenter: '', following: true,
    resyncs: 0, errors: [], appliedAt: {}, shownAt: {},
    counts() {
      let vertices = 0, edges = 0, faces = 0;
      for (const m of world.meshes.values()) { vertices += m.vertices.size; edges += m.edges.size; faces += m.faces.size; }
      return { meshes: world.meshes.size, texts: world.texts.size, vertices: vertices, edges: edges, faces: faces };
    },
    vertex(owner, mesh, id) {
      const m = world.meshes.get(keyOf(owner, mesh));
      const v = m && m.vertices.get(id);
      return v ? v.p.slice() : null;
    },
    // A vertex's position in the first mesh named `name`, or null.
    vertexOf(name, id) {
      for (const m of world.meshes.values()) {
        if (m.props.name === name) { const v = m.vertices.get(id); return v ? v.p.slice() : null; }
      }
      return null;
    },
    camera() { return { eye: view.camera.position.toArray(), up: view.camera.up.toArray() }; },
  };
  window.nubuck = report;

  function remember(table, seq, time) {
    table[seq] = time;
    const keys = Object.keys(table);
    if (keys.length > REPORT_KEEP) delete table[keys[0]];
  }

  const stateText = document.getElementById('state');
  const presenterText = document.getElementById('presenter');
  const positionText = document.getElementById('position');
  const lagText = document.getElementById('lag');

  function setState(state, text) {
    report.state = state;
    stateText.textContent = text || state;
    stateText.className = state === 'live' ? 'live' : state === 'refused' ? 'refused' : 'waiting';
  }

  const secret = (new URLSearchParams(location.hash.replace(/^#/, ''))).get('secret') || '';
  let socket = null, buffered = [], waiting = true, lastMessageAt = Date.now(), behind = 0;
  let refused = false;

  function send(message) { if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(message)); }

  function resync(why) {
    report.resyncs += 1;
    report.errors.push(why);
    if (report.errors.length > 20) report.errors.shift();
    waiting = true;
    buffered = [];
    setState('syncing', 'resyncing (' + why + ')');
    send({ resync: {} });
  }

  function applyUpdate(u) {
    const seq = Number(u.sequence || 0);
    if (u.heartbeat) {
      if (u.lecture && u.lecture !== '0' && u.lecture !== report.lecture) { resync('a new lecture'); return; }
      behind = Math.max(0, seq - report.sequence);
      if (seq > report.sequence) resync('updates were lost');
      return;
    }
    if (seq <= report.sequence) return;  // already in the snapshot
    if (seq !== report.sequence + 1) { resync('a gap after update ' + report.sequence); return; }
    try {
      if (u.world) applyWorld(u.owner || '0', u.world);
      else if (u.client) world.clients.set(String(u.client.instance), u.client);
      else if (u.remove_client_entities) {
        const owner = String(u.owner || '0');
        for (const [key, mesh] of [...world.meshes]) if (mesh.owner === owner) destroy(key);
        for (const key of [...world.texts.keys()]) if (key.split('/')[0] === owner) world.texts.delete(key);
      } else if (u.camera) presenterCameraChanged(u.camera);
      else if (u.pointer) { pointer = u.pointer; }
    } catch (e) {
      resync('an update did not apply: ' + e.message);
      return;
    }
    report.sequence = seq;
    remember(report.appliedAt, seq, performance.timeOrigin + performance.now());
    pendingShown.push(seq);
    view.needsRender = true;
  }

  function onSnapshot(s) {
    if (s.refused) { setState('syncing', 'waiting: ' + s.refused); return; }
    try {
      loadSnapshot(s);
    } catch (e) {
      clearWorld();
      resync('a snapshot did not apply: ' + e.message);
      return;
    }
    report.lecture = String(s.lecture || '0');
    report.sequence = Number(s.sequence || 0);
    report.presenter = s.presenter || '';
    presenterText.textContent = report.presenter ? 'presenter: ' + report.presenter : '';
    waiting = false;
    setState('live', 'live');
    if (s.camera) presenterCameraChanged(s.camera);
    pointer = s.pointer || null;
    const pending = buffered;
    buffered = [];
    for (const u of pending) { if (waiting) break; applyUpdate(u); }
    pendingShown.push(report.sequence);
    view.needsRender = true;
  }

  function onMessage(event) {
    lastMessageAt = Date.now();
    let message;
    try {
      message = JSON.parse(typeof event.data === 'string' ? event.data : new TextDecoder().decode(event.data));
    } catch (e) {
      report.errors.push('a message that is not JSON');
      return;
    }
    if (message.refused) {
      refused = true;
      setState('refused', 'refused: ' + message.refused);
      return;
    }
    if (message.snapshot) { onSnapshot(message.snapshot); return; }
    if (!message.update) return;
    if (waiting) {
      if (buffered.length < MAX_BUFFERED) buffered.push(message.update);
      return;
    }
    applyUpdate(message.update);
  }

  function connect() {
    // The lecture's WebSocket is on the page's port + 1.
    const secure = location.protocol === 'https:';
    const port = Number(location.port || (secure ? 443 : 80)) + 1;
    socket = new WebSocket((secure ? 'wss://' : 'ws://') + location.hostname + ':' + port + '/');
    socket.binaryType = 'arraybuffer';
    setState('connecting', 'connecting');
    socket.onopen = () => {
      waiting = true;
      buffered = [];
      setState('syncing', 'joining');
      send({ hello: { secret: secret } });
    };
    socket.onmessage = onMessage;
    socket.onclose = () => {
      socket = null;
      if (refused) return;
      setState('reconnecting', 'reconnecting');
      setTimeout(connect, 1000);
    };
  }
  if (!secret) setState('refused', 'this link has no #secret=...: ask for the lecture link');
  else connect();

  setInterval(() => {
    const silent = (Date.now() - lastMessageAt) / 1000;
    positionText.textContent = waiting ? '' : 'update ' + report.sequence + (behind > 0 ? ' (' + behind + ' behind)' : '');
    lagText.textContent = silent > 1.5 ? 'silent ' + silent.toFixed(0) + ' s' : '';
    if (!waiting && report.state === 'live' && silent * 1000 > SILENCE_RESYNC_MS) {
      lastMessageAt = Date.now();
      resync('the lecture went silent');
    }
  }, 500);
})();
