#!/usr/bin/env bash
# Prints the size table of docs/performance.md: `.text` bytes of the f32 UR5 and Panda
# `kinematics()` (the `#[inline(never)]` wrappers `ur5_kinematics` and
# `panda_kinematics`, into which the generated code is inlined; the calls to
# `sincosf` are not part of them), of the UR5's `analytic_ik()` (the wrapper
# `ur5_analytic_ik`; without libm's `sqrtf` and `atan2f`), of its
# `gravity_torques()` and `inverse_dynamics()` (`ur5_gravity_torques`,
# `ur5_inverse_dynamics`), of libm's `sincosf`, and of the whole
# example image and the `no_panic` image, at opt-level `s`
# (the crate's release profile) and `3`, for thumbv7em-none-eabihf.
# Needs arm-none-eabi-nm and arm-none-eabi-size (binutils-arm-none-eabi).
set -euo pipefail
cd "$(dirname "$0")"

declare -A size
for level in s 3; do
    dir=target/opt-level-$level
    CARGO_PROFILE_RELEASE_OPT_LEVEL=$level cargo build --quiet --release --locked --target-dir "$dir"
    image=$dir/thumbv7em-none-eabihf/release
    for symbol in ur5_kinematics panda_kinematics ur5_analytic_ik ur5_gravity_torques ur5_inverse_dynamics; do
        size[$symbol,$level]=$((16#$(arm-none-eabi-nm -S "$image/screwgen-firmware" |
            awk -v s="$symbol" '$4 == s { print $2 }')))
    done
    size[sincosf,$level]=$((16#$(arm-none-eabi-nm -S -C "$image/screwgen-firmware" |
        awk '$4 == "libm::math::sincosf::sincosf" { print $2 }')))
    size[image,$level]=$(arm-none-eabi-size "$image/screwgen-firmware" | awk 'NR == 2 { print $1 }')
    size[no_panic,$level]=$(arm-none-eabi-size "$image/no_panic" | awk 'NR == 2 { print $1 }')
done

echo "| \`.text\` bytes, thumbv7em-none-eabihf | opt-level \`s\` | opt-level \`3\` |"
echo "|---|---|---|"
echo "| UR5 \`kinematics()\` (6 joints: g_e, J^s, J^b) | ${size[ur5_kinematics,s]} | ${size[ur5_kinematics,3]} |"
echo "| Panda \`kinematics()\` (7 joints) | ${size[panda_kinematics,s]} | ${size[panda_kinematics,3]} |"
echo "| UR5 \`analytic_ik()\` (every closed-form solution; without \`sqrtf\`, \`atan2f\`) | ${size[ur5_analytic_ik,s]} | ${size[ur5_analytic_ik,3]} |"
echo "| UR5 \`gravity_torques()\` (g(θ)) | ${size[ur5_gravity_torques,s]} | ${size[ur5_gravity_torques,3]} |"
echo "| UR5 \`inverse_dynamics()\` (τ, recursive Newton–Euler) | ${size[ur5_inverse_dynamics,s]} | ${size[ur5_inverse_dynamics,3]} |"
echo "| libm \`sincosf\` (shared by both) | ${size[sincosf,s]} | ${size[sincosf,3]} |"
echo "| the whole example image (\`screwgen-firmware\`: both arms, \`solve_ik\`, \`analytic_ik\`, float printing) | ${size[image,s]} | ${size[image,3]} |"
echo "| the no-panic image (\`no_panic\`: both arms' four functions, the UR5's \`analytic_ik\`, \`gravity_torques\`, \`inverse_dynamics\` and \`solve_ik\`, no printing) | ${size[no_panic,s]} | ${size[no_panic,3]} |"
