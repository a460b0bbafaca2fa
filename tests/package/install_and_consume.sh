#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, then builds and runs two consumer
# projects that find stance with find_package(stance): one of stance::kinematics,
# one that plans with stance::planner (a problem built in code, a cancelled search);
# then the installed stance program plans from the installed data.
set -euo pipefail
build_dir=$1 source_dir=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build_dir" --prefix "$scratch/prefix" > /dev/null
# What the modules share but users do not see stays out of the install.
[[ -e $scratch/prefix/include/stance/planner/contact_planner.hpp ]]
[[ ! -e $scratch/prefix/include/stance/collision/detail ]]
for consumer in consumer planner_consumer; do
  cmake -S "$source_dir/tests/package/$consumer" -B "$scratch/$consumer" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
        -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build "$scratch/$consumer" -j2 > /dev/null
done
"$scratch/consumer/consumer" "$source_dir/robots/hrp2c/hrp2c.urdf" | tee "$scratch/kinematics.txt"
grep -q "nq=37 mass=58" "$scratch/kinematics.txt"
"$scratch/planner_consumer/planner_consumer" "$source_dir/robots/hrp2c/hrp2c.stance.yaml" | tee "$scratch/planner.txt"
grep -q "^planned: .* motion complete" "$scratch/planner.txt"
grep -q "^cancelled: returned" "$scratch/planner.txt"
# The installed program plans from the installed data, away from the source tree.
(cd "$scratch" && STANCE_DATA_DIR= "$scratch/prefix/bin/stance" plan "$scratch/prefix/share/stance/scenarios/default.yaml" \
   -o "$scratch/plan.json" --quiet 2> /dev/null)
[[ -s $scratch/plan.json ]]
"$scratch/prefix/bin/stance" reproduce --help | grep -qF "$scratch/prefix/share/stance/scenarios"
# The Python module, where the build has it, imported from the install.
if compgen -G "$scratch/prefix/lib/python3*/dist-packages/stance" > /dev/null; then
  (cd "$scratch" && PYTHONPATH=$(echo "$scratch"/prefix/lib/python3*/dist-packages) /usr/bin/python3 -c \
     "import stance; r = stance.Robot('$source_dir/robots/hrp2c/hrp2c.stance.yaml'); assert r.nq == 37; print('python: stance', stance.__version__)")
fi
echo "both consumers built and ran; the installed stance planned from its installed data"
