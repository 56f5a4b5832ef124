#!/usr/bin/env bash
# The pump in a hydraulic circuit: co-simulates build/circuits/pump_relief_valve.ssp (an
# induction motor drives the ExternalGearPump, which sucks from a tank and delivers into a
# hose guarded by a relief valve, with a load orifice back to the tank) through fmumaster
# cosim and prints a summary. Expects the build (tools/build.sh; tools/demo.sh runs both).
# Output files land in build/demo/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/build/demo"
mkdir -p "$out"
master="$root/build/bin/fmumaster"
circuit="$root/build/circuits/pump_relief_valve.ssp"
csv="$out/pump_relief_valve.csv"
stop="${GP_CIRCUIT_STOP_TIME:-0.5}"

variables=(hose.p hose.T pump.outlet.m_flow pump.outlet.m_flow_step reliefValve.m_flow load.m_flow reliefValve.stroke
  motor.shaft.speed pump.shaft.torque pump.outlet.T_out pump.performance.volumetricEfficiency
  pump.performance.totalEfficiency)
args=()
for v in "${variables[@]}"; do args+=(--output-variable "$v"); done

echo
echo "Co-simulating $circuit for $stop s (Gauss-Seidel, 1e-4 s communication step) ..."
"$master" cosim --stop-time "$stop" --step 1e-4 --stats --output-file "$csv" "${args[@]}" "$circuit" 2> "$out/pump_relief_valve_stats.txt"
cat "$out/pump_relief_valve_stats.txt"

# Means and extremes over the last 0.1 s (about three revolutions, after the start-up).
awk -F, -v stop="$stop" -v csv="$csv" '
  NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  $1 > stop - 0.1 + 1e-9 {
    n++; p = $col["hose.p"]; sp += p; if (n == 1 || p < pmin) pmin = p; if (n == 1 || p > pmax) pmax = p
    qp += $col["pump.outlet.m_flow_step"]; qv += $col["reliefValve.m_flow"]; ql += $col["load.m_flow"]
    w += $col["motor.shaft.speed"]; tq += $col["pump.shaft.torque"]; x += $col["reliefValve.stroke"]
    q = $col["pump.outlet.m_flow"]; if (n == 1 || q < qmin) qmin = q; if (n == 1 || q > qmax) qmax = q
    last_T = $col["hose.T"]; last_Tout = $col["pump.outlet.T_out"]
    etav = $col["pump.performance.volumetricEfficiency"]; eta = $col["pump.performance.totalEfficiency"]
  }
  END {
    rpm = 30 / 3.141592653589793
    printf "\nMotor (2.2 kW, 4 poles, 60 Hz) -> ExternalGearPump -> 1 m hose -> relief valve (100 bar) + load orifice\n"
    printf "  (means over the last 0.1 s of %s s)\n", stop
    printf "  steady outlet pressure      %8.2f bar (relief valve cracks at 101 bar absolute)\n", sp / n * 1e-5
    printf "  pressure ripple             %8.2f bar peak to peak (%.2f .. %.2f bar)\n", (pmax - pmin) * 1e-5, pmin * 1e-5, pmax * 1e-5
    printf "  pump delivery               %8.4f kg/s (%.2f L/min at 850 kg/m3); instantaneous %.3f .. %.3f kg/s\n", qp / n, qp / n / 850 * 60000, qmin, qmax
    printf "  relief valve / load orifice %8.4f / %.4f kg/s: the valve takes %.1f %% of the flow (stroke %.1f um)\n", qv / n, ql / n, 100 * qv / (qv + ql), 1e6 * x / n
    printf "  motor speed                 %8.1f rpm: %.1f rpm below synchronous 1800 rpm under %.2f N.m\n", w / n * rpm, 1800 - w / n * rpm, tq / n
    printf "  pump efficiency             %8.1f %% volumetric, %.1f %% total (last complete revolution)\n", 100 * etav, 100 * eta
    printf "  temperatures                %8.2f degC leaving the pump, %.2f degC in the hose (inlet 50.00)\n", last_Tout - 273.15, last_T - 273.15
    printf "\nTime series: %s\n", csv
  }' "$csv"
