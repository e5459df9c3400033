import { z } from 'zod';

/**
 * A SkeletonSpec is plain JSON describing an articulated 2D character:
 * rigid bodies in their spawn pose and the revolute joints between them.
 *
 * Units: metres, kilograms per square metre (2D density), radians
 * (counter-clockwise, world frame), newton-metres. The ground's top surface
 * is y = 0; +x is "forward".
 */

/** Skeleton ids are versioned: a change that alters motion gets a new id. */
export const SKELETON_ID_PATTERN = /^[a-z][a-z0-9_]*-v[0-9]+$/;
/** Body and joint names appear in clips and observations. */
export const NAME_PATTERN = /^[a-z][a-z0-9_]*$/;
/** How far (metres) a joint anchor may lie outside a body's outline and still count as on it. */
export const ANCHOR_TOLERANCE = 0.02;

const finite = () => z.number().finite();
const positive = (what: string) => z.number().finite().positive({ message: `${what} must be greater than 0` });

/**
 * The shape is filled in key by key, not written as an object literal. V8
 * gives every `{ x, y }` literal in the process the same hidden class, and a
 * literal whose x and y hold objects (here the zod schemas) turns that class's
 * fields from in-place doubles into tagged values, after which every number
 * written to such an object allocates a heap number. planck makes its vectors
 * with `{ x, y }` literals: this one literal made every physics step about
 * three times slower (walker-v1: 89 -> 32 µs per step). Results are the same.
 */
const vec2Shape: Record<'x' | 'y', ReturnType<typeof finite>> = Object.create(null);
vec2Shape.x = finite();
vec2Shape.y = finite();
export const vec2Schema = z.object(vec2Shape).strict();
export type Vec2Spec = z.infer<typeof vec2Schema>;

const bodyBase = {
  name: z.string().regex(NAME_PATTERN, 'a body name is lower-case letters, digits and _ (e.g. "thigh_left")'),
  /** Centre of the body at spawn, world frame (m). */
  position: vec2Schema,
  /** Spawn orientation (rad). Clips report angles relative to this. */
  angle: finite().default(0),
  /** 2D density (kg/m²). */
  density: positive('density').max(1e5),
  friction: z.number().finite().min(0).max(10).default(0.9),
};

/** An axis-aligned box in body coordinates: width along local x, height along local y. */
export const boxBodySchema = z
  .object({
    ...bodyBase,
    shape: z.literal('box'),
    width: positive('width').max(20),
    height: positive('height').max(20),
  })
  .strict();

/**
 * A capsule along local y: a rectangle of `length` between two half circles
 * of `radius`, so its total extent along y is length + 2 * radius.
 */
export const capsuleBodySchema = z
  .object({
    ...bodyBase,
    shape: z.literal('capsule'),
    radius: positive('radius').max(10),
    length: positive('length').max(20),
  })
  .strict();

export const bodySpecSchema = z.discriminatedUnion('shape', [boxBodySchema, capsuleBodySchema]);
export type BodySpec = z.infer<typeof bodySpecSchema>;

export const jointSpecSchema = z
  .object({
    name: z.string().regex(NAME_PATTERN, 'a joint name is lower-case letters, digits and _ (e.g. "hip_left")'),
    parent: z.string(),
    child: z.string(),
    /** World position of the joint at spawn (m). */
    anchor: vec2Schema,
    /** Limits of (child angle - parent angle - spawn difference), rad. */
    lowerAngle: z.number().finite().min(-Math.PI),
    upperAngle: z.number().finite().max(Math.PI),
    /** The largest torque the controller can apply (N·m); its outputs in [-1, 1] are scaled by it. */
    maxTorque: positive('maxTorque').max(1e5),
  })
  .strict();
export type JointSpec = z.infer<typeof jointSpecSchema>;

const skeletonShape = z
  .object({
    id: z.string().regex(SKELETON_ID_PATTERN, 'a skeleton id is a name and a version, e.g. "walker-v1"'),
    description: z.string().max(500).default(''),
    bodies: z.array(bodySpecSchema).min(1).max(32),
    joints: z.array(jointSpecSchema).max(31),
    /** The body whose height and forward travel the fitness terms measure. */
    pelvis: z.string(),
    /** Bodies that touch the ground when standing (foot height, contacts). */
    feet: z.array(z.string()).max(8).default([]),
    /** Episodes with termination end when the pelvis centre drops below this height (m). */
    pelvisMinHeight: z.number().finite().min(0),
    /**
     * Mirror-image body pairs `[left, right]` besides those the names already
     * pair (`thigh_left` with `thigh_right`): the gait report and the
     * symmetry prior compare each pair and the joints they hang from.
     */
    mirror: z.array(z.tuple([z.string(), z.string()])).max(16).optional(),
  })
  .strict();

export const skeletonSpecSchema = skeletonShape.superRefine((spec, ctx) => {
  const index = new Map<string, number>();
  spec.bodies.forEach((body, i) => {
    if (index.has(body.name)) {
      ctx.addIssue({ code: 'custom', path: ['bodies', i, 'name'], message: `duplicate body name "${body.name}"` });
    }
    index.set(body.name, i);
  });
  const known = () => [...index.keys()].join(', ');
  const checkBody = (name: string, path: (string | number)[]) => {
    if (!index.has(name)) ctx.addIssue({ code: 'custom', path, message: `unknown body "${name}" (bodies: ${known()})` });
  };
  checkBody(spec.pelvis, ['pelvis']);
  spec.feet.forEach((foot, i) => checkBody(foot, ['feet', i]));
  const mirrored = new Set<string>();
  spec.mirror?.forEach((pair, i) => {
    pair.forEach((name, side) => {
      checkBody(name, ['mirror', i, side]);
      if (mirrored.has(name)) ctx.addIssue({ code: 'custom', path: ['mirror', i, side], message: `body "${name}" is already in a mirrored pair` });
      mirrored.add(name);
    });
  });

  const jointNames = new Set<string>();
  const parentOf = new Map<string, string>();
  spec.joints.forEach((joint, i) => {
    if (jointNames.has(joint.name)) {
      ctx.addIssue({ code: 'custom', path: ['joints', i, 'name'], message: `duplicate joint name "${joint.name}"` });
    }
    jointNames.add(joint.name);
    checkBody(joint.parent, ['joints', i, 'parent']);
    checkBody(joint.child, ['joints', i, 'child']);
    if (joint.parent === joint.child) {
      ctx.addIssue({ code: 'custom', path: ['joints', i, 'child'], message: 'a joint cannot connect a body to itself' });
    }
    if (joint.lowerAngle > joint.upperAngle) {
      ctx.addIssue({ code: 'custom', path: ['joints', i, 'upperAngle'], message: 'upperAngle must be >= lowerAngle' });
    }
    if (parentOf.has(joint.child)) {
      ctx.addIssue({
        code: 'custom',
        path: ['joints', i, 'child'],
        message: `body "${joint.child}" already has a parent joint; each body hangs from at most one joint`,
      });
    } else {
      parentOf.set(joint.child, joint.parent);
    }
    const parent = spec.bodies[index.get(joint.parent) ?? -1];
    const child = spec.bodies[index.get(joint.child) ?? -1];
    if (parent && child && !containsPoint(parent, joint.anchor) && !containsPoint(child, joint.anchor)) {
      ctx.addIssue({
        code: 'custom',
        path: ['joints', i, 'anchor'],
        message: `anchor (${joint.anchor.x}, ${joint.anchor.y}) lies outside both "${joint.parent}" and "${joint.child}"`,
      });
    }
  });

  // The joints must form one tree hanging from the pelvis: walk up from every body.
  for (const body of spec.bodies) {
    const seen = new Set<string>([body.name]);
    let current = body.name;
    let parent = parentOf.get(current);
    while (parent !== undefined) {
      if (seen.has(parent)) {
        const i = spec.joints.findIndex((j) => j.child === current);
        ctx.addIssue({ code: 'custom', path: ['joints', i, 'parent'], message: `joint cycle through "${parent}"` });
        return;
      }
      seen.add(parent);
      current = parent;
      parent = parentOf.get(current);
    }
    if (current !== spec.pelvis && index.has(spec.pelvis)) {
      ctx.addIssue({
        code: 'custom',
        path: ['bodies', index.get(body.name) ?? 0, 'name'],
        message: `body "${body.name}" is not connected to the pelvis "${spec.pelvis}" by joints`,
      });
      return;
    }
  }
});

export type SkeletonSpec = z.infer<typeof skeletonSpecSchema>;
export type SkeletonSpecInput = z.input<typeof skeletonSpecSchema>;

/** Whether a world point lies on a body at spawn (within ANCHOR_TOLERANCE). Exact arithmetic only. */
export function containsPoint(body: BodySpec, point: Vec2Spec): boolean {
  // Rotating into body coordinates needs cos/sin of the spawn angle; bodies
  // with a non-zero spawn angle are checked against their bounding circle
  // instead, which keeps this module free of transcendental functions.
  const dx = point.x - body.position.x;
  const dy = point.y - body.position.y;
  const halfW = body.shape === 'box' ? body.width / 2 : body.radius;
  const halfH = body.shape === 'box' ? body.height / 2 : body.length / 2 + body.radius;
  if (body.angle !== 0) {
    const reach = Math.sqrt(halfW * halfW + halfH * halfH) + ANCHOR_TOLERANCE;
    return dx * dx + dy * dy <= reach * reach;
  }
  return Math.abs(dx) <= halfW + ANCHOR_TOLERANCE && Math.abs(dy) <= halfH + ANCHOR_TOLERANCE;
}

/** "joints[2].parent: unknown body ..." lines for a failed parse, one per issue. */
export function formatIssues(error: z.ZodError, prefix: (string | number)[] = []): string {
  return error.issues
    .map((issue) => `${formatPath([...prefix, ...(issue.path as (string | number)[])])}: ${issue.message}`)
    .join('\n');
}

export function formatPath(path: readonly (string | number)[]): string {
  let out = '';
  for (const part of path) {
    out += typeof part === 'number' ? `[${part}]` : out === '' ? part : `.${part}`;
  }
  return out === '' ? '(root)' : out;
}
