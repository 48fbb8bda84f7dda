// ltlmp plan viewer (docs/viewer.md). Reads the replay data ltlmp wrote into
// the page and draws it: a 3D replay with three.js for plans with motions,
// a 2D schematic of the location graph otherwise. Every pose comes from the
// data (ltlmp's forward kinematics); this script only interpolates between
// neighbouring samples and places meshes.
(function () {
  'use strict';

  var data = JSON.parse(document.getElementById('ltlmp-data').textContent);
  var $ = function (id) { return document.getElementById(id); };
  var steps = data.steps;
  var duration = Math.max(data.duration, 1e-6);
  var palette = ['#e6194b', '#3cb44b', '#4363d8', '#f58231', '#911eb4', '#42d4f4', '#f032e6',
                 '#bfef45', '#469990', '#9a6324', '#800000', '#808000', '#000075', '#a9a9a9'];
  var objectColour = function (o) { return palette[o % palette.length]; };

  var now = { time: 0, playing: false, speed: 1, step: -1, frames: 0, firstFrameMs: null, dirty: true };

  // --- guide steps ---------------------------------------------------------
  function stepAt(t) {
    if (steps.length === 0) return -1;
    var lo = 0, hi = steps.length - 1;
    while (lo < hi) {  // last step with t0 <= t
      var mid = (lo + hi + 1) >> 1;
      if (steps[mid].t0 <= t + 1e-9) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function graspedObject(st) {  // the object resting where the gripper is
    for (var o = 0; o < st.at.length; ++o) if (st.at[o] === st.ee) return o;
    return -1;
  }
  function stepText(st) {
    if (st.arms && data.arms && st.arm !== undefined) {
      // Several arms: when the step happens with the arms at once, if known.
      var when = st.when ? '[' + st.when[0] + (st.when[1] > st.when[0] ? '-' + st.when[1] : '') + '] ' : '';
      return when + data.arms[st.arm].name + ': ' + oneArmText(st);
    }
    return oneArmText(st);
  }
  function oneArmText(st) {
    var ee = data.nodes[st.ee];
    var held = st.holding >= 0 ? data.objects[st.holding] : null;
    switch (st.action) {
      case 'MOVE': return 'move, gripper at ' + ee;
      case 'HOLD': return 'carry ' + held + ', at ' + ee;
      case 'GRASP': {
        var g = graspedObject(st);
        return 'grasp ' + (g >= 0 ? data.objects[g] : '?') + ' at ' + ee;
      }
      case 'PLACE': return 'place ' + held + ' at ' + ee;
      default: return st.action + ' at ' + ee;
    }
  }

  // --- side panel ----------------------------------------------------------
  var guideItems = [], conjunctItems = [];
  function buildPanel() {
    if (data.map) return buildMapPanel();
    $('title').textContent = data.scenario;
    var cost = data.cost === null ? 'no cost' : 'cost ' + data.cost;
    $('summary').textContent = data.status + ', ' + data.abstraction + ' abstraction, ' + cost + ', ' +
      steps.length + ' steps' + (data.mode === '3d' ? ', ' + (data.stats.iterations || 0) + ' iteration(s)' : ' (task level)');
    $('formula').textContent = data.formula + (data.semantics === 'ltlf' ? '   [LTLf]' : '');
    var ul = $('conjuncts');
    data.conjuncts.forEach(function (c) {
      var li = document.createElement('li');
      li.textContent = c;
      ul.appendChild(li);
      conjunctItems.push(li);
    });
    var ol = $('guide');
    steps.forEach(function (st, i) {
      var li = document.createElement('li');
      li.appendChild(document.createTextNode(stepText(st)));
      var d = document.createElement('span');
      d.className = 'dfa';
      d.textContent = 'q' + st.dfa;
      li.appendChild(d);
      if (i > 0 && steps[i - 1].dfa !== st.dfa) li.classList.add('changes');
      li.addEventListener('click', function () { pause(); seek(st.t0); });
      ol.appendChild(li);
      guideItems.push(li);
    });
    if (steps.length === 0) {
      $('guide').textContent = 'no guide (' + data.status + ')';
      if (data.explanation) {  // why: the conjuncts or the facts of the geometry
        var why = document.createElement('div');
        why.id = 'why';
        why.textContent = 'why: ' + data.explanation.text;
        var facts = document.createElement('ul');
        // The root causes first (plan files of before have none).
        (data.explanation.causes || []).concat(data.explanation.facts).forEach(function (f) {
          var li = document.createElement('li');
          li.textContent = f;
          facts.appendChild(li);
        });
        why.appendChild(facts);
        $('guide').appendChild(why);
      }
    }
  }
  // --- reachability map panel (data.map, `ltlmp reach --html`) ------------
  var mapClasses = ['both', 'top', 'side', 'neither'];
  var mapLegend = {
    both: 'side and top grasps both reach',
    top: 'only a top grasp reaches',
    side: 'only a side grasp reaches',
    neither: 'no grasp reaches (hover: why)'
  };
  var mapPhrase = {
    both: 'side and top grasps reach it', top: 'only a top grasp reaches it',
    side: 'only a side grasp reaches it', neither: 'no grasp reaches it'
  };
  // One kind at one point: its grasp, reachable or not, and the record's
  // text without the point's and the object's names ("ik: no IK solution ...").
  function kindText(p, name, k) {
    if (!k.offered) return name + ': the probe has no grasp of this kind';
    var prefix = p.name + ' ' + data.map.object + ' ' + k.grasp, text = k.text;
    if (text.indexOf(prefix) === 0) text = text.slice(prefix.length).replace(/^:\s*/, '');
    return name + (k.grasp !== name ? ' (' + k.grasp + ')' : '') + (k.reachable ? ' \u2714 ' : ' \u2718 ') + text +
      (k.allowed ? '' : ' [the planner does not use ' + name + ' grasps of ' + data.map.object + ': its approach]');
  }
  function mapPointText(i) {
    var mp = data.map, p = mp.points[i], sf = mp.surfaces[p.surface];
    var lines = [p.name + ' on ' + (sf ? sf.name : '?') + ' at (' + p.xyz.map(function (v) { return v.toFixed(3); }).join(', ') +
                 '): ' + mapPhrase[p['class']]];
    p.arms.forEach(function (a) {
      var who = a.arm ? 'arm ' + a.arm + ', ' : '';
      lines.push(who + kindText(p, 'side', a.side));
      lines.push(who + kindText(p, 'top', a.top));
    });
    return lines.join('\n');
  }
  function buildMapPanel() {
    var mp = data.map;
    $('title').textContent = data.scenario + ': reachability map';
    $('summary').textContent = 'where a location would work: ' + mp.object + ' resting at each point, checked as the planner ' +
      'checks its pre-images (ltlmp reach), robot at home';
    ['task-section', 'guide-section'].forEach(function (id) { $(id).hidden = true; });
    ['prev', 'play', 'next', 'timeline', 'clock', 'speed-label'].forEach(function (id) { if ($(id)) $(id).hidden = true; });
    $('map-section').hidden = false;
    var probe = mp.probe, size = probe.kind === 'box' ? probe.size.join(' x ') + ' m'
      : probe.kind === 'cylinder' ? 'radius ' + probe.size[0] + ' m, height ' + probe.size[1] + ' m' : probe.size.join(' x ');
    var info = 'probe: ' + mp.object + ' (' + probe.kind + ', ' + size + '), its approach: ' + probe.approach + '. ' +
      mp.points.length + ' points on ' + mp.surfaces.length + ' surface' + (mp.surfaces.length === 1 ? '' : 's') + ' (' +
      mp.surfaces.map(function (sf) { return sf.name + ': ' + sf.points + ' at ' + sf.spacing.toFixed(3) + ' m'; }).join('; ') +
      '), ' + mp.margin.toFixed(3) + ' m from the edges' + (mp.arms.length > 1 ? ', arms ' + mp.arms.join(', ') + ' (any arm counts)' : '') +
      '; computed in ' + mp.seconds.toFixed(1) + ' s.';
    (mp.skipped || []).forEach(function (sf) {
      info += ' Left out: ' + sf.name + ' (the robot stands on it, and none of ' + sf.probed + ' points probed on it is reachable).';
    });
    if (probe.approach !== 'any')
      info += ' The planner uses only ' + probe.approach + ' grasps of ' + mp.object + '; the map shows both kinds.';
    $('map-summary').textContent = info;
    var ul = $('map-legend');
    mapClasses.forEach(function (c) {
      var li = document.createElement('li');
      li.dataset.mapClass = c;
      var sw = document.createElement('span');
      sw.className = 'swatch';
      sw.style.background = mp.colours[c];
      li.appendChild(sw);
      li.appendChild(document.createTextNode(mapLegend[c] + ': ' + mp.counts[c]));
      ul.appendChild(li);
    });
    $('map-pick').textContent = 'Click a disc for its causes.';
  }

  function updatePanel(i) {
    if (i === now.step) return;
    if (now.step >= 0 && guideItems[now.step]) guideItems[now.step].classList.remove('current');
    now.step = i;
    if (i < 0) return;
    var li = guideItems[i];
    li.classList.add('current');
    var box = $('panel').getBoundingClientRect(), r = li.getBoundingClientRect();
    if (r.top < box.top || r.bottom > box.bottom) li.scrollIntoView({ block: 'nearest' });
    var st = steps[i];
    conjunctItems.forEach(function (item, k) { item.className = st.conjuncts[k] || 'open'; });
    var dfa = $('dfa');
    dfa.textContent = 'step ' + i + ': DFA state ' + st.dfa + (st.accepting ? ' (accepting: the task holds)' : '');
    dfa.className = st.accepting ? 'accepting' : '';
  }

  // --- 3D replay -----------------------------------------------------------
  function View3D(stage) {
    var scn = data.scene, smp = data.samples, F = scn.robot.frames;
    var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    stage.appendChild(renderer.domElement);
    var scene = new THREE.Scene();
    scene.background = new THREE.Color(0xf4f5f7);
    var camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
    camera.up.set(0, 0, 1);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 0.85));
    var sun = new THREE.DirectionalLight(0xffffff, 0.55);
    sun.position.set(2, -1.5, 4);
    scene.add(sun);

    function setPose(o3, p) { o3.position.set(p[0], p[1], p[2]); o3.quaternion.set(p[3], p[4], p[5], p[6]); }
    // scene.meshes: one BufferGeometry per entry, shared by every shape
    // that references it (docs/viewer.md, "Meshes").
    function decodeBase64(text) {
      var bin = window.atob(text), bytes = new Uint8Array(bin.length);
      for (var i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
      return bytes.buffer;
    }
    var meshGeometries = (scn.meshes || []).map(function (e) {
      var g = new THREE.BufferGeometry();
      var position = new THREE.BufferAttribute(new Float32Array(decodeBase64(e.vertices)), 3);
      var indices = e.index === 'uint32' ? new Uint32Array(decodeBase64(e.indices))
                                          : new Uint16Array(decodeBase64(e.indices));
      if (g.setAttribute) g.setAttribute('position', position); else g.addAttribute('position', position);
      g.setIndex(new THREE.BufferAttribute(indices, 1));
      g.computeVertexNormals();
      g.computeBoundingBox();
      g.computeBoundingSphere();
      return g;
    });
    var meshUses = meshGeometries.map(function () { return 0; });
    function shapeMesh(kind, size, material, mesh) {
      var g;
      if (kind === 'mesh') {
        var m0 = new THREE.Mesh(meshGeometries[mesh], material);
        m0.userData.meshIndex = mesh;
        meshUses[mesh] += 1;
        return m0;
      }
      if (kind === 'box') g = new THREE.BoxBufferGeometry(size[0], size[1], size[2]);
      else if (kind === 'sphere') g = new THREE.SphereBufferGeometry(size[0], 24, 16);
      else {  // cylinder or capsule: three's axis is y, ours z
        g = new THREE.CylinderBufferGeometry(size[0], size[0], size[1], 24);
        g.rotateX(Math.PI / 2);
      }
      var m = new THREE.Mesh(g, material);
      if (kind !== 'capsule') return m;
      var grp = new THREE.Group();
      grp.add(m);
      [-1, 1].forEach(function (s) {
        var cap = new THREE.Mesh(new THREE.SphereBufferGeometry(size[0], 16, 12), material);
        cap.position.z = s * size[1] / 2;
        grp.add(cap);
      });
      return grp;
    }
    function label(text, colour) {
      var c = document.createElement('canvas'), ctx = c.getContext('2d');
      ctx.font = '600 28px system-ui, sans-serif';
      c.width = Math.ceil(ctx.measureText(text).width) + 16;
      c.height = 40;
      ctx.font = '600 28px system-ui, sans-serif';
      ctx.fillStyle = 'rgba(255,255,255,0.85)';
      ctx.fillRect(0, 0, c.width, c.height);
      ctx.fillStyle = colour || '#222';
      ctx.textBaseline = 'middle';
      ctx.fillText(text, 8, 21);
      var tex = new THREE.CanvasTexture(c);
      tex.minFilter = THREE.LinearFilter;
      var s = new THREE.Sprite(new THREE.SpriteMaterial({ map: tex, depthTest: false }));
      var h = 0.035;
      s.scale.set(h * c.width / c.height, h, 1);
      s.renderOrder = 10;
      sprites.push(s);
      return s;
    }

    // The camera frames the locations and the robot; obstacles (a floor, a
    // wall) only lower the grid.
    var bounds = new THREE.Box3(), floor = Infinity, sprites = [];
    // Robot: one group per chain frame (the last is the tool).
    var frames = [];
    for (var f = 0; f < F; ++f) { frames.push(new THREE.Group()); scene.add(frames[f]); }
    var linkMat = new THREE.MeshStandardMaterial({ color: 0xb8c4d0, roughness: 0.6, metalness: 0.2 });
    var gripMat = new THREE.MeshStandardMaterial({ color: 0x56606a, roughness: 0.5, metalness: 0.3 });
    scn.robot.bodies.forEach(function (b) {
      b.shapes.forEach(function (sh) {
        var m = shapeMesh(sh.kind, sh.size, b.gripper ? gripMat : linkMat, sh.mesh);
        setPose(m, sh.pose);
        m.userData.owner = 'link ' + b.link;
        frames[b.frame].add(m);
      });
    });
    var obstacleMat = new THREE.MeshStandardMaterial({ color: 0xd8ccb6, roughness: 0.9 });
    scn.obstacles.forEach(function (ob) {
      var m;
      if (ob.kind === 'points') {
        // A point cloud: its voxels' centres (float32 x, y, z), drawn as dots.
        var pg = new THREE.BufferGeometry();
        pg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(decodeBase64(ob.points)), 3));
        m = new THREE.Points(pg, new THREE.PointsMaterial({ color: 0x8c7f6a, size: ob.resolution || 0.01 }));
      } else {
        m = shapeMesh(ob.kind, ob.size, obstacleMat, ob.mesh);
      }
      setPose(m, ob.pose);
      m.userData.owner = 'obstacle ' + ob.name;
      scene.add(m);
      m.updateMatrixWorld(true);
      floor = Math.min(floor, new THREE.Box3().setFromObject(m).min.z);
    });
    var locMat = new THREE.MeshBasicMaterial({ color: 0x3a6ea5, transparent: true, opacity: 0.35 });
    scn.locations.forEach(function (l, i) {
      var disc = new THREE.Mesh(new THREE.CircleBufferGeometry(0.045, 32), locMat);
      setPose(disc, l.pose);
      disc.position.z += 0.001;
      scene.add(disc);
      var labels = data.locations[i].labels;
      var s = label(l.name + (labels.length ? ' (' + labels.join(', ') + ')' : ''), '#1d4f80');
      s.position.set(l.pose[0], l.pose[1], l.pose[2] + 0.012);
      s.center.set(0.5, 1.3);
      scene.add(s);
      bounds.expandByPoint(new THREE.Vector3(l.pose[0], l.pose[1], l.pose[2]));
    });
    // The reachability map: a disc per point, in its class's colour, just
    // above its surface (under the locations' discs).
    var mapDiscs = [];
    if (data.map) {
      var mapMat = {}, mapGeo = {};
      mapClasses.forEach(function (c) {
        mapMat[c] = new THREE.MeshBasicMaterial({ color: new THREE.Color(data.map.colours[c]), side: THREE.DoubleSide });
      });
      data.map.points.forEach(function (p, i) {
        var sf = data.map.surfaces[p.surface], r = Math.max(0.004, 0.35 * (sf ? sf.spacing : 0.05)), key = r.toFixed(6);
        if (!mapGeo[key]) mapGeo[key] = new THREE.CircleBufferGeometry(r, 20);
        var d = new THREE.Mesh(mapGeo[key], mapMat[p['class']]);
        d.position.set(p.xyz[0], p.xyz[1], p.xyz[2] + 0.0005);
        d.userData.mapPoint = i;
        d.userData.radius = r;
        d.userData.owner = 'map ' + p.name;
        scene.add(d);
        mapDiscs.push(d);
        bounds.expandByPoint(new THREE.Vector3(p.xyz[0], p.xyz[1], p.xyz[2]));
      });
    }
    var objects = scn.objects.map(function (o, i) {
      // The object's frame (a group), its shape placed in it by its pose (a
      // mesh object's recentres the mesh on its bounds' centre).
      var m = new THREE.Group(), inner = shapeMesh(o.kind, o.size,
        new THREE.MeshStandardMaterial({ color: objectColour(i), roughness: 0.5 }), o.mesh);
      if (o.pose) setPose(inner, o.pose);
      inner.userData.owner = 'object ' + o.name;
      m.add(inner);
      scene.add(m);
      var matrix = function (h) {
        return new THREE.Matrix4().compose(new THREE.Vector3(h[0], h[1], h[2]),
          new THREE.Quaternion(h[3], h[4], h[5], h[6]), new THREE.Vector3(1, 1, 1));
      };
      // Several arms: the object in each arm's tool frame (each grasps at its own height).
      // Each way of holding it (samples.grasp, samples.grasp_by pick one).
      return { mesh: m, held: matrix(o.held), heldArms: (o.held_arms || []).map(matrix), rest: o.rest,
               grasps: (o.grasps || []).map(matrix),
               graspsArms: (o.grasps_arms || []).map(function (g) { return g.map(matrix); }) };
    });

    // Ground grid under everything, sized to the scene at the start.
    var pose0 = function (f) { return smp.poses.slice(f * 7, f * 7 + 7); };
    for (var f0 = 0; f0 < F; ++f0) { var p0 = pose0(f0); bounds.expandByPoint(new THREE.Vector3(p0[0], p0[1], p0[2])); }
    var centre = bounds.getCenter(new THREE.Vector3()), size = bounds.getSize(new THREE.Vector3());
    var extent = Math.max(size.x, size.y, size.z, 0.4);
    // Labels stay readable from the default camera of a large scene.
    sprites.forEach(function (sp) { sp.scale.multiplyScalar(Math.sqrt(Math.max(1, extent / 0.9))); });
    var grid = new THREE.GridHelper(Math.ceil(extent * 2), Math.ceil(extent * 2) * 10, 0xb0b4ba, 0xd8dbe0);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(centre.x, centre.y, Math.min(bounds.min.z, floor) - 0.001);
    scene.add(grid);

    var controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.addEventListener('change', function () { now.dirty = true; });
    this.resetView = function () {
      // From the front right, above; a small scene from a little further
      // (relatively) than a large one.
      var dir = new THREE.Vector3(0.72, -0.6, 0.5).normalize().multiplyScalar(1.4 * extent + 0.8);
      camera.position.copy(centre).add(dir);
      controls.target.copy(centre);
      controls.update();
      now.dirty = true;
    };
    this.resetView();

    function resize() {
      var w = stage.clientWidth || 640, h = stage.clientHeight || 480;
      renderer.setSize(w, h, false);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      now.dirty = true;
    }
    window.addEventListener('resize', resize);
    resize();

    // Pose of chain frame f at time t: between samples k and k + 1. The page
    // interpolates poses, never joint values: the samples come from
    // ltlmp::motion's forward kinematics at most max_sample_step apart along
    // each edge, cut the short way round for a continuous joint
    // (RobotModel::interpolate), and a slerp between two nearby frames is
    // the short way too, so no angle needs wrapping here.
    var T = smp.t, qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
    function sampleAt(t) {
      var lo = 0, hi = T.length - 1;
      while (lo < hi) { var mid = (lo + hi + 1) >> 1; if (T[mid] <= t) lo = mid; else hi = mid - 1; }
      return lo;
    }
    var toolMatrix = new THREE.Matrix4(), m4 = new THREE.Matrix4();
    var shown = [];
    this.draw = function (t) {
      var k = sampleAt(t), k1 = Math.min(k + 1, T.length - 1);
      var a = k1 > k ? Math.min(1, Math.max(0, (t - T[k]) / (T[k1] - T[k]))) : 0;
      var P = smp.poses;
      for (var f = 0; f < F; ++f) {
        var i = (k * F + f) * 7, j = (k1 * F + f) * 7, g = frames[f];
        g.position.set(P[i] + a * (P[j] - P[i]), P[i + 1] + a * (P[j + 1] - P[i + 1]), P[i + 2] + a * (P[j + 2] - P[i + 2]));
        qa.set(P[i + 3], P[i + 4], P[i + 5], P[i + 6]);
        qb.set(P[j + 3], P[j + 4], P[j + 5], P[j + 6]);
        THREE.Quaternion.slerp(qa, qb, g.quaternion, a);
        g.updateMatrixWorld(true);
      }
      toolMatrix.copy(frames[F - 1].matrixWorld);
      var held = smp.held[k], st = steps[smp.step[k]] || null;
      // Several arms: each arm's tool frame (robot.tools) and held object (samples.held_by).
      var tools = scn.robot.tools, A = tools ? tools.length : 0;
      shown = objects.map(function (o, n) {
        for (var a = 0; a < A; ++a) {
          if (smp.held_by[k * A + a] !== n) continue;
          var ga = smp.grasp_by ? smp.grasp_by[k * A + a] : 0;
          m4.multiplyMatrices(frames[tools[a]].matrixWorld,
                              (o.graspsArms[a] && o.graspsArms[a][ga]) || o.heldArms[a]);
          m4.decompose(o.mesh.position, o.mesh.quaternion, o.mesh.scale);
          return 'gripper';
        }
        if (!A && held === n) {
          var gi = smp.grasp ? smp.grasp[k] : 0;
          m4.multiplyMatrices(toolMatrix, o.grasps[gi] || o.held);
          m4.decompose(o.mesh.position, o.mesh.quaternion, o.mesh.scale);
          return 'gripper';
        }
        var loc = st ? st.at[n] : data.initial[n];
        if (loc < 0 && st) {  // just put down (PLACE) or about to be lifted: where its arm is
          loc = st.ee;
          if (st.arms) st.arms.forEach(function (a) { if (a.holding === n) loc = a.ee; });
        }
        o.mesh.visible = !!o.rest[loc];  // resting at an intermediate node: not drawn
        if (o.rest[loc]) setPose(o.mesh, o.rest[loc]);
        return data.nodes[loc];
      });
      renderer.render(scene, camera);
    };
    this.objects = function () {
      var out = {};
      objects.forEach(function (o, n) {
        o.mesh.updateMatrixWorld(true);
        var p = new THREE.Vector3().setFromMatrixPosition(o.mesh.matrixWorld);
        out[data.objects[n]] = { at: shown[n], position: [p.x, p.y, p.z] };
      });
      return out;
    };
    this.frames = function () {  // world poses of the chain frames as drawn
      return frames.map(function (g) {
        return [g.position.x, g.position.y, g.position.z, g.quaternion.x, g.quaternion.y, g.quaternion.z, g.quaternion.w];
      });
    };
    // The mesh table as drawn: per entry its geometry's vertex and triangle
    // counts and how many THREE.Mesh objects share it; per mesh shape in the
    // scene its entry, owner and world-space bounding box (of its vertices,
    // as last drawn).
    this.meshes = function () {
      scene.updateMatrixWorld(true);
      var shapes = [], v = new THREE.Vector3();
      scene.traverse(function (o) {
        if (!o.isMesh || o.userData.meshIndex === undefined) return;
        var pos = o.geometry.attributes.position, box = new THREE.Box3();
        for (var i = 0; i < pos.count; ++i) box.expandByPoint(v.fromBufferAttribute(pos, i).applyMatrix4(o.matrixWorld));
        shapes.push({ mesh: o.userData.meshIndex, owner: o.userData.owner || null,
                      min: [box.min.x, box.min.y, box.min.z], max: [box.max.x, box.max.y, box.max.z] });
      });
      return {
        entries: meshGeometries.map(function (g, k) {
          return { name: scn.meshes[k].name, hull: scn.meshes[k].hull, vertices: g.attributes.position.count,
                   triangles: g.index.count / 3, uses: meshUses[k] };
        }),
        shapes: shapes
      };
    };
    this.canvas = renderer.domElement;
    this.readPixels = function () {
      var gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
      var px = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      return { width: w, height: h, data: px, background: [244, 245, 247] };
    };

    // The map's discs: the one under the pointer (the others in the scene
    // do not hide it), where one is on screen, what was drawn.
    var ray = new THREE.Raycaster(), ndc = new THREE.Vector2();
    this.mapPick = function (clientX, clientY) {
      if (!mapDiscs.length) return -1;
      var rect = renderer.domElement.getBoundingClientRect();
      ndc.set((clientX - rect.left) / rect.width * 2 - 1, -(clientY - rect.top) / rect.height * 2 + 1);
      ray.setFromCamera(ndc, camera);
      var hits = ray.intersectObjects(mapDiscs, false);
      return hits.length ? hits[0].object.userData.mapPoint : -1;
    };
    this.mapScreen = function (i) {
      var rect = renderer.domElement.getBoundingClientRect();
      var v = mapDiscs[i].position.clone().project(camera);
      return [rect.left + (v.x + 1) / 2 * rect.width, rect.top + (1 - v.y) / 2 * rect.height];
    };
    // Per disc also its centre on screen and the colour drawn there (the
    // canvas as last drawn; null off the canvas).
    this.mapInfo = function () {
      if (!data.map) return null;
      var counts = { both: 0, top: 0, side: 0, neither: 0, other: 0 };
      var px = this.readPixels(), rect = renderer.domElement.getBoundingClientRect();
      var sx = px.width / Math.max(rect.width, 1), sy = px.height / Math.max(rect.height, 1);
      var hex = function (v) { return (v < 16 ? '0' : '') + v.toString(16); };
      var self = this;
      var discs = mapDiscs.map(function (d, i) {
        var colour = '#' + d.material.color.getHexString(), cls = 'other';
        mapClasses.forEach(function (c) { if (data.map.colours[c] === colour) cls = c; });
        counts[cls] += 1;
        var at = self.mapScreen(i), drawn = null;
        var x = Math.floor((at[0] - rect.left) * sx), y = Math.floor((at[1] - rect.top) * sy);
        if (x >= 0 && y >= 0 && x < px.width && y < px.height) {
          var k = ((px.height - 1 - y) * px.width + x) * 4;  // WebGL rows run bottom up
          drawn = '#' + hex(px.data[k]) + hex(px.data[k + 1]) + hex(px.data[k + 2]);
        }
        return { point: d.userData.mapPoint, colour: colour, 'class': cls, radius: d.userData.radius,
                 position: [d.position.x, d.position.y, d.position.z], screen: at, drawn: drawn };
      });
      return { discs: discs, counts: counts };
    };
  }

  // --- 2D schematic --------------------------------------------------------
  function View2D(stage) {
    var canvas = document.createElement('canvas');
    stage.appendChild(canvas);
    var ctx = canvas.getContext('2d');
    var nodes = data.layout.nodes, edges = data.layout.edges;
    var minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
    nodes.forEach(function (n) {
      minX = Math.min(minX, n.x); maxX = Math.max(maxX, n.x); minY = Math.min(minY, n.y); maxY = Math.max(maxY, n.y);
    });
    var scale = 1, ox = 0, oy = 0, shown = [], eePos = [0, 0];
    function resize() {
      var dpr = window.devicePixelRatio || 1;
      var w = stage.clientWidth || 640, h = stage.clientHeight || 480;
      canvas.width = w * dpr; canvas.height = h * dpr;
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      var margin = 70;
      scale = Math.min((w - 2 * margin) / Math.max(maxX - minX, 1e-3), (h - 2 * margin) / Math.max(maxY - minY, 1e-3));
      scale = Math.min(scale, 160);
      ox = w / 2 - scale * (minX + maxX) / 2;
      oy = h / 2 + scale * (minY + maxY) / 2;
      now.dirty = true;
    }
    window.addEventListener('resize', resize);
    resize();
    function xy(n) { return [ox + scale * nodes[n].x, oy - scale * nodes[n].y]; }
    var R = function () { return Math.max(12, Math.min(26, scale * 0.28)); };
    this.resetView = function () { resize(); };
    function box(x, y, s, colour, text) {
      ctx.fillStyle = colour;
      ctx.strokeStyle = '#222';
      ctx.lineWidth = 1;
      ctx.fillRect(x - s / 2, y - s / 2, s, s);
      ctx.strokeRect(x - s / 2, y - s / 2, s, s);
      ctx.fillStyle = '#111';
      ctx.font = '600 11px system-ui, sans-serif';
      ctx.textAlign = 'center';
      ctx.fillText(text, x, y - s / 2 - 4);
    }
    this.draw = function (t) {
      var w = canvas.width / (window.devicePixelRatio || 1), h = canvas.height / (window.devicePixelRatio || 1);
      ctx.fillStyle = '#f4f5f7';
      ctx.fillRect(0, 0, w, h);
      ctx.strokeStyle = '#b8bcc4';
      ctx.lineWidth = 1.5;
      edges.forEach(function (e) {
        var a = xy(e[0]), b = xy(e[1]);
        ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
      });
      var r = R();
      nodes.forEach(function (n, i) {
        var p = xy(i);
        ctx.fillStyle = n.location ? '#ffffff' : '#dde3ea';
        ctx.strokeStyle = n.location ? '#3a6ea5' : '#7a8694';
        ctx.lineWidth = 2;
        ctx.beginPath();
        if (n.location) ctx.arc(p[0], p[1], r, 0, 2 * Math.PI); else ctx.rect(p[0] - r, p[1] - r, 2 * r, 2 * r);
        ctx.fill(); ctx.stroke();
        ctx.fillStyle = '#1d4f80';
        ctx.font = '12px system-ui, sans-serif';
        ctx.textAlign = 'center';
        var text = n.name + (n.labels && n.labels.length ? ' (' + n.labels.join(', ') + ')' : '');
        ctx.fillText(text, p[0], p[1] + r + 14);
      });
      var i = stepAt(t), st = i >= 0 ? steps[i] : null;
      var s = r * 0.95;
      // The resting objects (held ones are drawn with their gripper below).
      shown = data.objects.map(function (name, o) {
        var loc = st ? st.at[o] : data.initial[o];
        if (loc < 0) return 'gripper';
        var p = xy(loc);
        box(p[0], p[1], s, objectColour(o), name);
        return data.nodes[loc];
      });
      if (data.arms) {
        // Several arms: each end effector slides from this step's node to
        // the next one's, drawn in its own colour with its name.
        var colours = ['#e07b00', '#7a3fb0', '#1a8a5a', '#b03060'];
        var k0 = st && i + 1 < steps.length ? Math.min(1, Math.max(0, (t - st.t0) / Math.max(st.t1 - st.t0, 1e-9))) : 0;
        data.arms.forEach(function (arm, k) {
          var from = st && st.arms ? st.arms[k].ee : arm.start, to = from;
          if (st && st.arms && i + 1 < steps.length && steps[i + 1].arms) to = steps[i + 1].arms[k].ee;
          var pa = xy(from), pb = xy(to);
          var q = [pa[0] + k0 * (pb[0] - pa[0]), pa[1] + k0 * (pb[1] - pa[1]) + (k - 0.5 * (data.arms.length - 1)) * 4];
          if (k === 0) eePos = q;
          ctx.strokeStyle = colours[k % colours.length];
          ctx.lineWidth = 4;
          ctx.beginPath();
          ctx.arc(q[0], q[1], r + 6 + 5 * k, 0, 2 * Math.PI);
          ctx.stroke();
          ctx.fillStyle = colours[k % colours.length];
          ctx.font = 'bold 11px system-ui, sans-serif';
          ctx.textAlign = 'center';
          ctx.fillText(arm.name, q[0], q[1] - r - 10 - 5 * k);
          var h = st && st.arms ? st.arms[k].holding : -1;
          if (h >= 0) box(q[0] + r * 0.9, q[1] - r * 0.9, s * 0.9, objectColour(h), data.objects[h]);
        });
        return;
      }
      // The end effector slides from this step's node to the next one's.
      var from = st ? st.ee : data.robot_start, to = from, a = 0;
      if (st && i + 1 < steps.length) {
        to = steps[i + 1].ee;
        a = Math.min(1, Math.max(0, (t - st.t0) / Math.max(st.t1 - st.t0, 1e-9)));
      }
      var pa = xy(from), pb = xy(to);
      eePos = [pa[0] + a * (pb[0] - pa[0]), pa[1] + a * (pb[1] - pa[1])];
      ctx.strokeStyle = '#e07b00';
      ctx.lineWidth = 4;
      ctx.beginPath();
      ctx.arc(eePos[0], eePos[1], r + 6, 0, 2 * Math.PI);
      ctx.stroke();
      if (st && st.holding >= 0) box(eePos[0] + r * 0.9, eePos[1] - r * 0.9, s * 0.9, objectColour(st.holding), data.objects[st.holding]);
    };
    this.objects = function () {
      var out = {};
      data.objects.forEach(function (name, o) {
        var at = shown[o];
        var n = at === 'gripper' ? -1 : data.nodes.indexOf(at);
        out[name] = { at: at, position: n >= 0 ? [nodes[n].x, nodes[n].y, 0] : null };
      });
      return out;
    };
    this.frames = function () { return []; };
    this.meshes = function () { return { entries: [], shapes: [] }; };
    this.canvas = canvas;
    this.readPixels = function () {
      var img = ctx.getImageData(0, 0, canvas.width, canvas.height);
      return { width: canvas.width, height: canvas.height, data: img.data, background: [244, 245, 247] };
    };
  }

  // --- timeline and controls -----------------------------------------------
  var stage = $('stage'), view;
  function showMessage(text) { var m = $('message'); m.textContent = text; m.hidden = false; }
  if (data.mode === '3d') {
    try {
      view = new View3D(stage);
    } catch (e) {
      showMessage('3D view unavailable (' + e.message + '): showing the schematic instead.');
      while (stage.lastChild && stage.lastChild.id !== 'message') stage.removeChild(stage.lastChild);
      view = new View2D(stage);
    }
  } else {
    view = new View2D(stage);
  }
  buildPanel();

  // The map: hover shows a point's causes next to the pointer, a click
  // keeps them in the panel.
  var tipPoint = -1, pickedPoint = -1, downAt = null;
  function showTip(i, x, y) {
    var tip = $('map-tip');
    tipPoint = i;
    if (i < 0) { tip.hidden = true; return; }
    var rect = stage.getBoundingClientRect();
    tip.textContent = mapPointText(i);
    tip.hidden = false;
    // Below right of the pointer, or above / left of it where it would not fit.
    var w = tip.offsetWidth, h = tip.offsetHeight, left = x - rect.left + 14, top = y - rect.top + 14;
    if (left + w > rect.width) left = Math.max(0, x - rect.left - 14 - w);
    if (top + h > rect.height) top = Math.max(0, y - rect.top - 14 - h);
    tip.style.left = left + 'px';
    tip.style.top = top + 'px';
  }
  function pickPoint(i) {
    pickedPoint = i;
    $('map-pick').textContent = i >= 0 ? mapPointText(i) : 'Click a disc for its causes.';
  }
  if (data.map && view.mapPick) {
    var surface = view.canvas;
    surface.addEventListener('mousemove', function (e) { showTip(view.mapPick(e.clientX, e.clientY), e.clientX, e.clientY); });
    surface.addEventListener('mouseleave', function () { showTip(-1, 0, 0); });
    surface.addEventListener('mousedown', function (e) { downAt = [e.clientX, e.clientY]; });
    surface.addEventListener('click', function (e) {
      // A drag that orbits the camera is no click.
      if (downAt && Math.abs(e.clientX - downAt[0]) + Math.abs(e.clientY - downAt[1]) > 4) return;
      pickPoint(view.mapPick(e.clientX, e.clientY));
    });
  }

  var slider = $('timeline'), playButton = $('play');
  function seek(t) {
    now.time = Math.min(duration, Math.max(0, t));
    now.dirty = true;
  }
  function play() {
    if (now.time >= duration - 1e-9) now.time = 0;
    now.playing = true;
    playButton.innerHTML = '&#10074;&#10074;';
  }
  function pause() {
    now.playing = false;
    playButton.innerHTML = '&#9654;';
    now.dirty = true;
  }
  function stepForward() {
    pause();
    var i = stepAt(now.time);
    if (i + 1 < steps.length) seek(steps[i + 1].t0); else seek(duration);
  }
  function stepBack() {
    pause();
    var i = stepAt(now.time);
    if (i < 0) return seek(0);
    if (now.time > steps[i].t0 + 1e-6 && now.time < duration) seek(steps[i].t0);
    else seek(i > 0 ? steps[i - 1].t0 : 0);
  }
  function renderNow() {
    view.draw(now.time);
    updatePanel(stepAt(now.time));
    slider.value = String(Math.round(now.time / duration * 10000));
    $('clock').textContent = now.time.toFixed(1) + ' / ' + duration.toFixed(1) + ' s';
    now.frames += 1;
    if (now.firstFrameMs === null) now.firstFrameMs = performance.now();
    now.dirty = false;
  }
  var last = null;
  function tick(ts) {
    if (last !== null && now.playing) {
      now.time += (ts - last) / 1000 * now.speed;
      if (now.time >= duration) { now.time = duration; pause(); }
      now.dirty = true;
    }
    last = ts;
    if (now.dirty) renderNow();
    window.requestAnimationFrame(tick);
  }

  playButton.addEventListener('click', function () { if (now.playing) pause(); else play(); });
  $('prev').addEventListener('click', stepBack);
  $('next').addEventListener('click', stepForward);
  $('reset').addEventListener('click', function () { view.resetView(); });
  $('speed').addEventListener('change', function (e) { now.speed = parseFloat(e.target.value); });
  slider.addEventListener('input', function () { pause(); seek(slider.value / 10000 * duration); });
  window.addEventListener('keydown', function (e) {
    if (e.target && e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { e.preventDefault(); if (now.playing) pause(); else play(); }
    else if (e.key === 'ArrowRight') stepForward();
    else if (e.key === 'ArrowLeft') stepBack();
    else if (e.key === 'r') view.resetView();
  });

  // Start: "#t=SECONDS" or "#step=N" opens paused there; otherwise it plays.
  var hash = window.location.hash.replace(/^#/, '');
  var mt = /(?:^|&)t=([0-9.]+)/.exec(hash), ms = /(?:^|&)step=([0-9]+)/.exec(hash);
  if (mt) seek(parseFloat(mt[1]));
  else if (ms && steps.length) seek(steps[Math.min(steps.length - 1, parseInt(ms[1], 10))].t0);
  else if (!/paused/.test(hash) && steps.length) play();
  renderNow();
  window.requestAnimationFrame(tick);

  // --- test hook -----------------------------------------------------------
  var lastPixels = null;
  window.ltlmpViewer = {
    version: data.version,
    mode: data.mode,
    duration: duration,
    steps: steps.length,
    seek: function (t) { seek(t); renderNow(); },
    play: play,
    pause: function () { pause(); renderNow(); },
    setSpeed: function (x) { now.speed = x; },
    stepForward: function () { stepForward(); renderNow(); },
    stepBack: function () { stepBack(); renderNow(); },
    resetView: function () { view.resetView(); renderNow(); },
    renderNow: renderNow,
    meshes: function () { return view.meshes(); },
    // The reachability map (null on other pages): every disc as drawn (its
    // point, colour, class by colour, radius, position) and the counts per
    // class; a disc's centre on screen (CSS pixels); the hover tip and the
    // clicked point.
    map: function () { return view.mapInfo ? view.mapInfo() : null; },
    mapScreen: function (i) { return view.mapScreen(i); },
    mapTip: function () { return { shown: !$('map-tip').hidden, point: tipPoint, text: $('map-tip').textContent }; },
    mapPicked: function () { return { point: pickedPoint, text: $('map-pick').textContent }; },
    state: function () {
      var i = stepAt(now.time), st = i >= 0 ? steps[i] : null;
      return {
        time: now.time, duration: duration, playing: now.playing, speed: now.speed, step: i,
        action: st ? st.action : null, ee: st ? data.nodes[st.ee] : null,
        holding: st && st.holding >= 0 ? data.objects[st.holding] : null,
        dfaState: st ? st.dfa : null, accepting: st ? st.accepting : false,
        conjuncts: data.conjuncts.map(function (c, k) { return { text: c, status: st ? st.conjuncts[k] : 'open' }; }),
        objects: view.objects(), frames: view.frames(),
        rendered: now.frames, firstFrameMs: now.firstFrameMs
      };
    },
    // Pixel statistics of the canvas as last drawn (every 4th pixel).
    // changed: sampled pixels that differ from the previous call's.
    pixels: function () {
      var p = view.readPixels(), d = p.data, bg = p.background, seen = {}, distinct = 0, fg = 0, n = 0, hash = 2166136261;
      var prev = lastPixels, keys = [], changed = 0;
      for (var i = 0; i < d.length; i += 16) {
        var key = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
        keys.push(key);
        if (prev && prev[keys.length - 1] !== key) ++changed;
        if (!seen[key]) { seen[key] = 1; ++distinct; }
        if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 12) ++fg;
        hash = Math.imul(hash ^ key, 16777619) >>> 0;
        ++n;
      }
      lastPixels = keys;
      return { width: p.width, height: p.height, distinct: distinct, foreground: fg / Math.max(n, 1), hash: hash,
               changed: prev && prev.length === keys.length ? changed / Math.max(n, 1) : null };
    }
  };
})();
