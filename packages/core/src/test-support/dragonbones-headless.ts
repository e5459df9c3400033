/**
 * The DragonBones runtime (npm @cocos/dragonbones-js, a fork of
 * DragonBonesJS 5.7) without a renderer, for tests: a factory whose slots
 * draw nothing, so that a `_ske.json` can be parsed, an armature built, an
 * animation posed and its bones read in Node. Its type declarations lag its
 * code in two places (BaseFactory._buildSlot and Slot.init take the armature
 * third and second); the calls below follow the code.
 */
import * as db from '@cocos/dragonbones-js';

class HeadlessSlot extends db.Slot {
  // The runtime pools objects by their class's string form.
  static override toString(): string {
    return '[class HeadlessSlot]';
  }
  protected override _initDisplay(): void {}
  protected override _disposeDisplay(): void {}
  protected override _onUpdateDisplay(): void {}
  protected override _addDisplay(): void {}
  protected override _replaceDisplay(): void {}
  protected override _removeDisplay(): void {}
  protected override _updateZOrder(): void {}
  override _updateVisible(): void {}
  protected override _updateBlendMode(): void {}
  protected override _updateColor(): void {}
  protected override _updateFrame(): void {}
  protected override _updateMesh(): void {}
  override _updateGlueMesh(): void {}
  protected override _updateTransform(): void {}
  protected override _identityTransform(): void {}
}

class HeadlessTexture extends db.TextureData {
  static override toString(): string {
    return '[class HeadlessTexture]';
  }
}

class HeadlessAtlas extends db.TextureAtlasData {
  static override toString(): string {
    return '[class HeadlessAtlas]';
  }
  override createTexture(): db.TextureData {
    return db.BaseObject.borrowObject(HeadlessTexture);
  }
}

/** Events go nowhere. */
const silent = {
  hasDBEventListener: (): boolean => false,
  dispatchDBEvent: (): void => {},
  addDBEventListener: (): void => {},
  removeDBEventListener: (): void => {},
  // The deprecated names that the declarations still list.
  hasEvent: (): boolean => false,
  addEvent: (): void => {},
  removeEvent: (): void => {},
};

class HeadlessProxy implements db.IArmatureProxy {
  private built: db.Armature | undefined;
  hasDBEventListener = silent.hasDBEventListener;
  dispatchDBEvent = silent.dispatchDBEvent;
  addDBEventListener = silent.addDBEventListener;
  removeDBEventListener = silent.removeDBEventListener;
  hasEvent = silent.hasEvent;
  addEvent = silent.addEvent;
  removeEvent = silent.removeEvent;
  dbInit(armature: db.Armature): void {
    this.built = armature;
  }
  dbClear(): void {}
  dbUpdate(): void {}
  dispose(): void {}
  get armature(): db.Armature {
    return this.built!;
  }
  get animation(): db.Animation {
    return this.built!.animation;
  }
}

export class HeadlessDragonBonesFactory extends db.BaseFactory {
  constructor() {
    super();
    // Bones' globals in the format's own frame: pixels, y down, clockwise angles.
    db.DragonBones.yDown = true;
    this._dragonBones = new db.DragonBones(silent);
  }
  protected override _buildTextureAtlasData(textureAtlasData: db.TextureAtlasData | null): db.TextureAtlasData {
    return textureAtlasData ?? db.BaseObject.borrowObject(HeadlessAtlas);
  }
  protected override _buildArmature(dataPackage: db.BuildArmaturePackage): db.Armature {
    const armature = db.BaseObject.borrowObject(db.Armature);
    const proxy = new HeadlessProxy();
    armature.init(dataPackage.armature!, proxy, proxy, this._dragonBones);
    return armature;
  }
  protected override _buildSlot(_dataPackage: db.BuildArmaturePackage, slotData: db.SlotData, armature: unknown): db.Slot {
    const slot = db.BaseObject.borrowObject(HeadlessSlot);
    slot.init(slotData, armature as db.DisplayData[], {}, {});
    return slot;
  }
}

/** A bone's pose as the runtime computes it (px, y down; rotation in rad, clockwise on screen). */
export function boneGlobal(bone: db.Bone): { x: number; y: number; rotation: number } {
  bone.updateGlobalTransform();
  return { x: bone.global.x, y: bone.global.y, rotation: bone.global.rotation };
}
