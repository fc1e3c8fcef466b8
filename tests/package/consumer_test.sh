#!/usr/bin/env bash
# The installed package as its users meet it: `cmake --install` into a staging prefix, then
#   - the consumer project (tests/package/consumer) configured with find_package(cmerl) against
#     it, built and run;
#   - the installed cmerl executable finding its experiments in <prefix>/share/cmerl, with the
#     build tree out of reach (nothing points back at the sources);
#   - the installed Python package, when built, importing from the prefix.
# Usage: consumer_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
stage=$work/stage

cmake --install "$build" --prefix "$stage" >"$work/install.log" || { cat "$work/install.log"; exit 1; }
test -f "$stage/lib/cmake/cmerl/cmerlConfig.cmake"
test -f "$stage/include/cmerl/backends/kernel.h"

cmake -S "$source/tests/package/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$stage" \
  -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
"$work/consumer/consumer"

# The install must not read the source or build tree: run it from elsewhere, without them.
experiments=$(cd "$work" && env -u CMERL_DATA_DIR -u CMERL_EXPERIMENTS "$stage/bin/cmerl" list experiments)
grep -q "^fig3_1" <<<"$experiments" || { echo "installed cmerl lists no fig3_1:"; echo "$experiments"; exit 1; }
if strings "$stage/bin/cmerl" | grep -qF "$source/"; then
  echo "the installed cmerl holds the source path $source"; exit 1
fi
echo "installed cmerl: $(wc -l <<<"$experiments") experiments from its own share/cmerl"

# A network comes from the install's own module (<libdir>/cmerl/libcmerl_torch.so), not the
# build tree's: a one-iteration DQN run.
test -n "$(find "$stage" -path "*/cmerl/libcmerl_torch.so")" || { echo "no module installed"; exit 1; }
cat > "$work/dqn.yaml" <<'YAML'
algorithm: dqn
iterations: 1
mdp: {name: mountain_car}
kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04], state_bandwidth: 0.5}
model: {hidden: [8]}
loop: {horizon: 20, eval_episodes: 1}
YAML
loaded=$(cd "$work" && env -u CMERL_TORCH_MODULE LD_DEBUG=files "$stage/bin/cmerl" run \
         --config dqn.yaml --out dqn 2>&1 >/dev/null | grep -o "file=[^ ]*libcmerl_torch.so" | sort -u || true)
test -f "$work/dqn/results.csv" || { echo "the installed cmerl's DQN run failed"; exit 1; }
[[ $loaded == "file=$stage/"* ]] || { echo "the installed cmerl's network module is not the install's: $loaded"; exit 1; }
echo "installed cmerl: a network from ${loaded#file=}"

package=$(find "$stage" -path "*-packages/cmerl/__init__.py" | head -1)
if [ -n "$package" ]; then
  root=$(cd "$work" && PYTHONPATH=$(dirname "$(dirname "$package")") /usr/bin/python3 -c \
         "import cmerl; print(cmerl.data_root())")
  [ "$root" = "$stage/share/cmerl" ] || { echo "installed Python module reads $root"; exit 1; }
  echo "installed Python module: data root $root"
fi
