// The runtime example (examples/runtime.html): one evolved character from the
// crowd server put into a game's own planck world, stepped each frame by its
// controller. It imports nothing but @crowdanim/core/runtime.
import { createCharacter, planck, RUNTIME_DEFAULTS, type Character } from '@crowdanim/core/runtime';

const canvas = document.querySelector<HTMLCanvasElement>('#game')!;
const statusLine = document.querySelector<HTMLElement>('#status')!;
const ctx = canvas.getContext('2d')!;
const SCALE = 120; // px per metre

/** The game's world: its gravity, its ground, a crate to walk into. */
function gameWorld(): planck.World {
  const world = new planck.World({ gravity: new planck.Vec2(0, RUNTIME_DEFAULTS.gravity) });
  world.createBody({ type: 'static' }).createFixture({ shape: new planck.Box(100, 0.5, new planck.Vec2(90, -0.5), 0), friction: 1 });
  const crate = world.createBody({ type: 'dynamic', position: new planck.Vec2(6, 0.15) });
  crate.createFixture({ shape: new planck.Box(0.15, 0.15), density: 50, friction: 0.8 });
  return world;
}

async function loadSolution(): Promise<{ config: unknown; genome: ArrayBuffer; id: number }> {
  const wanted = new URLSearchParams(location.search).get('id');
  let id = wanted === null ? NaN : Number(wanted);
  if (!Number.isInteger(id)) {
    const list = (await (await fetch('/api/solutions?sort=fitness&limit=100')).json()) as { items: { id: number; skeleton: string }[] };
    const walker = list.items.find((s) => s.skeleton === 'walker-v1') ?? list.items[0];
    if (!walker) throw new Error('the server has no solutions');
    id = walker.id;
  }
  const detail = (await (await fetch(`/api/solutions/${id}`)).json()) as { config: unknown };
  const genome = await (await fetch(`/api/solutions/${id}/genome`)).arrayBuffer();
  return { config: detail.config, genome, id };
}

function draw(world: planck.World, character: Character): void {
  const pelvis = character.pelvis.getPosition();
  ctx.fillStyle = '#eef4fa';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.save();
  ctx.translate(canvas.width / 2 - pelvis.x * SCALE, canvas.height * 0.8);
  ctx.scale(SCALE, -SCALE);
  ctx.lineWidth = 1 / SCALE;
  for (let body = world.getBodyList(); body; body = body.getNext()) {
    const mine = character.bodies.includes(body);
    ctx.fillStyle = body.isStatic() ? '#d9cfbd' : mine ? '#2f6da3' : '#c9a66b';
    for (let f = body.getFixtureList(); f; f = f.getNext()) {
      const shape = f.getShape();
      if (shape.getType() !== 'polygon') continue;
      const vertices = (shape as planck.Polygon).m_vertices;
      ctx.beginPath();
      vertices.forEach((v, i) => {
        const p = body.getWorldPoint(v);
        if (i === 0) ctx.moveTo(p.x, p.y);
        else ctx.lineTo(p.x, p.y);
      });
      ctx.closePath();
      ctx.fill();
      ctx.stroke();
    }
  }
  ctx.restore();
}

async function main(): Promise<void> {
  const { config, genome, id } = await loadSolution();
  const world = gameWorld();
  const character = createCharacter({ config, genome, world, position: { x: 0, y: 0 } });
  canvas.addEventListener('click', () => character.push(character.bodies.indexOf(character.pelvis), { x: 25, y: 0 }));
  let last = performance.now();
  let owed = 0;
  const frame = (now: number) => {
    // Fixed 60 Hz steps, as the controller was evolved with, whatever the display's rate.
    owed = Math.min(owed + (now - last) / 1000, 0.1);
    last = now;
    while (owed >= RUNTIME_DEFAULTS.timeStep) {
      owed -= RUNTIME_DEFAULTS.timeStep;
      character.control();
      world.step(RUNTIME_DEFAULTS.timeStep, RUNTIME_DEFAULTS.velocityIterations, RUNTIME_DEFAULTS.positionIterations);
    }
    draw(world, character);
    const x = character.pelvis.getPosition().x;
    statusLine.textContent = `Solution ${id}: ${x.toFixed(1)} m, ${character.standing() ? 'standing' : 'fallen'} (click to push)`;
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}

main().catch((e: unknown) => {
  statusLine.textContent = `Could not start: ${e instanceof Error ? e.message : String(e)}`;
});
