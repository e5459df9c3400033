;; The controller kernel's sums (controller/simd-dot.ts), in WebAssembly SIMD.
;; `pnpm --filter @crowdanim/core wasm:build` compiles this file into dot-wasm.ts;
;; a test checks that the two agree.
;;
;; dot: for unit pairs p in [0, pairs), out[p] = the sums over k in [k0, kEnd) of x[k] * w[p][k],
;; each lane a double sum from 0 with k ascending: tfjs's cpu order (kernel.ts), and f64x2.mul and
;; f64x2.add round each lane exactly as JavaScript's * and + do (no fused multiply-add), so the
;; result is the same to the bit. Two pairs (four units) run side by side.
;;   x    doubles at xPtr (float32 values)
;;   w    pair-interleaved doubles at wPtr: pair p's entry k (units 2p, 2p+1) at (p * inputs + k) * 16
;;   out  one f64x2 per pair at outPtr
(module
  (import "env" "memory" (memory 1))
  (func (export "dot") (param $x i32) (param $w i32) (param $out i32) (param $k0 i32) (param $kEnd i32) (param $pairs i32) (param $inputs i32)
    (local $p i32) (local $k i32) (local $wa i32) (local $wb i32) (local $xk v128) (local $a v128) (local $b v128) (local $stride i32)
    (local.set $stride (i32.shl (local.get $inputs) (i32.const 4)))
    (block $done
      (loop $pairs2
        (br_if $done (i32.gt_s (i32.add (local.get $p) (i32.const 2)) (local.get $pairs)))
        (local.set $wa (i32.add (local.get $w) (i32.shl (i32.add (i32.mul (local.get $p) (local.get $inputs)) (local.get $k0)) (i32.const 4))))
        (local.set $wb (i32.add (local.get $wa) (local.get $stride)))
        (local.set $a (v128.const f64x2 0 0))
        (local.set $b (v128.const f64x2 0 0))
        (local.set $k (local.get $k0))
        (block $kdone
          (loop $kloop
            (br_if $kdone (i32.ge_s (local.get $k) (local.get $kEnd)))
            (local.set $xk (f64x2.splat (f64.load (i32.add (local.get $x) (i32.shl (local.get $k) (i32.const 3))))))
            (local.set $a (f64x2.add (local.get $a) (f64x2.mul (local.get $xk) (v128.load (local.get $wa)))))
            (local.set $b (f64x2.add (local.get $b) (f64x2.mul (local.get $xk) (v128.load (local.get $wb)))))
            (local.set $wa (i32.add (local.get $wa) (i32.const 16)))
            (local.set $wb (i32.add (local.get $wb) (i32.const 16)))
            (local.set $k (i32.add (local.get $k) (i32.const 1)))
            (br $kloop)))
        (v128.store (i32.add (local.get $out) (i32.shl (local.get $p) (i32.const 4))) (local.get $a))
        (v128.store (i32.add (local.get $out) (i32.shl (i32.add (local.get $p) (i32.const 1)) (i32.const 4))) (local.get $b))
        (local.set $p (i32.add (local.get $p) (i32.const 2)))
        (br $pairs2)))
    (if (i32.lt_s (local.get $p) (local.get $pairs))
      (then
        (local.set $wa (i32.add (local.get $w) (i32.shl (i32.add (i32.mul (local.get $p) (local.get $inputs)) (local.get $k0)) (i32.const 4))))
        (local.set $a (v128.const f64x2 0 0))
        (local.set $k (local.get $k0))
        (block $kdone1
          (loop $kloop1
            (br_if $kdone1 (i32.ge_s (local.get $k) (local.get $kEnd)))
            (local.set $a (f64x2.add (local.get $a) (f64x2.mul (f64x2.splat (f64.load (i32.add (local.get $x) (i32.shl (local.get $k) (i32.const 3))))) (v128.load (local.get $wa)))))
            (local.set $wa (i32.add (local.get $wa) (i32.const 16)))
            (local.set $k (i32.add (local.get $k) (i32.const 1)))
            (br $kloop1)))
        (v128.store (i32.add (local.get $out) (i32.shl (local.get $p) (i32.const 4))) (local.get $a)))))
)
