#!/usr/bin/env bash
# The main job: installs what is missing, builds and packages the FMUs, then simulates the
# default ExternalGearPump (2000 rpm, 1 -> 101 bar, ISO VG 46 at 50 degC) through fmumaster
# and prints a summary; then co-simulates the pump in its circuit (motor, hose, relief valve,
# load orifice: tools/demo_circuit.sh). Output files land in build/demo/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/build.sh"

out="$root/build/demo"
mkdir -p "$out"
fmu="$root/build/fmus/ExternalGearPump.fmu"
csv="$out/external_gear_pump.csv"
master="$root/build/bin/fmumaster"

"$master" info "$fmu" > "$out/external_gear_pump_info.txt"
variables=(inlet.V_flow outlet.V_flow inlet.m_flow outlet.m_flow shaft.torque toothSpace.p toothSpace.psi
  performance.volumetricEfficiency performance.volumetricEfficiencyByMass performance.hydromechanicalEfficiency
  performance.totalEfficiency
  performance.meanOutletVolumeFlow performance.meanInletMassFlow performance.meanOutletMassFlow
  performance.meanTorque performance.meanShaftPower performance.completedRevolutions
  losses.meanTipLeakage losses.meanLateralLeakage losses.meanDrainLeakage
  outlet.T_out inletChamber.T drain.T toothSpace.T performance.meanOutletTemperature
  performance.meanInletEnthalpyFlow performance.meanOutletEnthalpyFlow
  losses.meanTipShearPower losses.meanLateralShearPower losses.meanDrainShearPower losses.meanMeshFrictionPower
  losses.meanBearingPower
  gear1.x gear1.y gear2.x gear2.y gear1.eccentricityRatio gear2.eccentricityRatio gear1.minimumTipGap gear2.minimumTipGap
  bearing1.force bearing2.force casing.forceX casing.forceY mesh.force mesh.transmissionError
  dynamics.naturalFrequency1 dynamics.naturalFrequency2 dynamics.naturalFrequency3 dynamics.naturalFrequency4
  dynamics.naturalFrequency5 dynamics.naturalFrequency6 dynamics.modeKind1 dynamics.modeKind2 dynamics.modeKind3
  dynamics.modeKind4 dynamics.modeKind5 dynamics.modeKind6)
args=()
for v in "${variables[@]}"; do args+=(--output-variable "$v"); done

echo "Simulating $fmu (thermal model) for 1 s (33 revolutions) with a 1e-4 s communication step ..."
start=$(date +%s.%N)
"$master" simulate "$fmu" --stop-time 1.0 --output-interval 1e-4 --output-file "$csv" "${args[@]}"
end=$(date +%s.%N)

awk -F, -v wall="$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" -v csv="$csv" '
  NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  { for (i = 1; i <= NF; i++) last[i] = $i; t = $1 }
  END {
    printf "\nExternalGearPump at 2000 rpm, inlet 1 bar, outlet 101 bar, ISO VG 46 at 50 degC\n"
    printf "  (means over the last complete revolution, %d revolutions simulated)\n", last[col["performance.completedRevolutions"]]
    printf "  mean outlet flow            %8.3f L/min\n", last[col["performance.meanOutletVolumeFlow"]] * 60000
    printf "  mean shaft torque           %8.3f N.m\n", last[col["performance.meanTorque"]]
    printf "  mean shaft power            %8.1f W\n", last[col["performance.meanShaftPower"]]
    printf "  volumetric efficiency       %8.2f %% (by volume at outlet density; by mass %.2f %%)\n", 100 * last[col["performance.volumetricEfficiency"]], 100 * last[col["performance.volumetricEfficiencyByMass"]]
    printf "  hydromechanical efficiency  %8.2f %%\n", 100 * last[col["performance.hydromechanicalEfficiency"]]
    printf "  total efficiency            %8.2f %%\n", 100 * last[col["performance.totalEfficiency"]]
    printf "  leakage tip / lateral / drain %6.3f / %.3f / %.3f L/min\n", last[col["losses.meanTipLeakage"]] * 60000,
      last[col["losses.meanLateralLeakage"]] * 60000, last[col["losses.meanDrainLeakage"]] * 60000
    min = last[col["performance.meanInletMassFlow"]]; mout = last[col["performance.meanOutletMassFlow"]]
    printf "  mass balance in / out       %8.5f / %.5f kg/s (%+.1e)\n", min, mout, mout / min - 1
    printf "  outlet temperature          %8.2f degC (inlet 50.00; mixing-cup mean %.2f)\n",
      last[col["outlet.T_out"]] - 273.15, last[col["performance.meanOutletTemperature"]] - 273.15
    printf "  inlet chamber / drain       %8.2f / %.2f degC\n", last[col["inletChamber.T"]] - 273.15, last[col["drain.T"]] - 273.15
    printf "  friction power tip / lateral / drain interface / mesh / bearings\n"
    printf "                              %.1f / %.1f / %.1f / %.1f / %.1f W\n", last[col["losses.meanTipShearPower"]],
      last[col["losses.meanLateralShearPower"]], last[col["losses.meanDrainShearPower"]],
      last[col["losses.meanMeshFrictionPower"]], last[col["losses.meanBearingPower"]]
    printf "  gear micromotion (quasi-static, needle bearings; instantaneous at the end)\n"
    printf "    drive gear centre         %+6.2f / %+6.2f um (x / y), eccentricity ratio %.2f, smallest tip gap %.1f um\n",
      1e6 * last[col["gear1.x"]], 1e6 * last[col["gear1.y"]], last[col["gear1.eccentricityRatio"]], 1e6 * last[col["gear1.minimumTipGap"]]
    printf "    driven gear centre        %+6.2f / %+6.2f um (x / y), eccentricity ratio %.2f, smallest tip gap %.1f um\n",
      1e6 * last[col["gear2.x"]], 1e6 * last[col["gear2.y"]], last[col["gear2.eccentricityRatio"]], 1e6 * last[col["gear2.minimumTipGap"]]
    printf "    bearing loads             %8.0f / %.0f N (drive / driven gear), on the casing %.0f / %.0f N (x / y)\n",
      last[col["bearing1.force"]], last[col["bearing2.force"]], last[col["casing.forceX"]], last[col["casing.forceY"]]
    printf "  mesh force                  %8.0f N, static transmission error %.2f um\n", last[col["mesh.force"]],
      1e6 * last[col["mesh.transmissionError"]]
    split("bending gear 1,bending gear 2,torsion", kind, ",")
    printf "  natural frequencies (linearised 6-DOF gear model about the mean loads of the last revolution)\n"
    for (i = 1; i <= 6; i++)
      printf "    mode %d                    %8.0f Hz  %s\n", i, last[col["dynamics.naturalFrequency" i]], kind[last[col["dynamics.modeKind" i]]]
    dh = last[col["performance.meanOutletEnthalpyFlow"]] - last[col["performance.meanInletEnthalpyFlow"]]
    ps = last[col["performance.meanShaftPower"]]
    printf "  first law: enthalpy rise    %8.1f W against %.1f W shaft power (%+.2f %%, still warming up)\n", dh, ps, 100 * (dh / ps - 1)
    printf "  wall time                   %8.2f s for %.3f s simulated, including unpacking the FMU\n", wall, t
    printf "                              and the geometry preprocessing (build/bin/fmu_realtime measures the stepping alone)\n"
    printf "\nTime series: %s\n", csv
  }' "$csv"

# The same pump with the gears as vibrating bodies (model.gearMotion = dynamic, paper 001):
# three revolutions, the vibration over the last one.
dynamic_csv="$out/external_gear_pump_dynamic.csv"
echo
echo "Simulating the same pump with model.gearMotion = dynamic for 0.1 s (3 revolutions) ..."
"$master" simulate "$fmu" --stop-time 0.1 --output-interval 1e-5 --start-value model.gearMotion dynamic \
  --output-file "$dynamic_csv" --output-variable shaft.torque --output-variable mesh.force \
  --output-variable mesh.coastForce --output-variable bearing1.force --output-variable gear1.y \
  --output-variable mesh.transmissionError --output-variable performance.meanTorque \
  --output-variable performance.volumetricEfficiency
awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; n = 0; next }
  $1 >= 0.07 {
    for (k = 1; k <= 5; k++) {
      name = k == 1 ? "shaft.torque" : k == 2 ? "mesh.force" : k == 3 ? "bearing1.force" : k == 4 ? "gear1.y" : "mesh.transmissionError"
      v = $col[name]
      if (n == 0 || v < lo[k]) lo[k] = v
      if (n == 0 || v > hi[k]) hi[k] = v
      sum[k] += v
    }
    coast = $col["mesh.coastForce"] > coast ? $col["mesh.coastForce"] : coast
    n++; etav = $col["performance.volumetricEfficiency"]; torque = $col["performance.meanTorque"]
  }
  END {
    printf "\nDynamic gears (6 degrees of freedom in the integration; over the last revolution: mean, min - max)\n"
    printf "  shaft torque (drive shaft)  %8.3f N.m, %.3f - %.3f (revolution mean %.3f; eta_v %.2f %%)\n", sum[1] / n, lo[1], hi[1], torque, 100 * etav
    printf "  mesh force (drive flanks)   %8.0f N, %.0f - %.0f; coast flanks at most %.0f N\n", sum[2] / n, lo[2], hi[2], coast
    printf "  transmission error          %8.2f um, %.2f - %.2f\n", 1e6 * sum[5] / n, 1e6 * lo[5], 1e6 * hi[5]
    printf "  drive gear bearing load     %8.0f N, %.0f - %.0f\n", sum[3] / n, lo[3], hi[3]
    printf "  drive gear centre y         %8.2f um, %.2f - %.2f\n", 1e6 * sum[4] / n, 1e6 * lo[4], 1e6 * hi[4]
  }' "$dynamic_csv"
echo "Time series: $dynamic_csv"

# The lateral gaps as Reynolds films under pressure-balanced bushings (model.films =
# reynolds, paper 000): three revolutions, the last one summarised.
films_csv="$out/external_gear_pump_films.csv"
echo
echo "Simulating the same pump with model.films = reynolds for 0.1 s (3 revolutions) ..."
"$master" simulate "$fmu" --stop-time 0.1 --output-interval 1e-4 --start-value model.films reynolds \
  --output-file "$films_csv" --output-variable bushing.gap --output-variable bushing.tiltY \
  --output-variable lateralFilm.minimumGap --output-variable lateralFilm.contactForce \
  --output-variable lateralFilm.asperityTorque --output-variable losses.meanLateralLeakage \
  --output-variable losses.meanDrainLeakage --output-variable performance.meanTorque \
  --output-variable performance.volumetricEfficiency
awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; n = 0; next }
  $1 >= 0.07 {
    for (k = 1; k <= 4; k++) {
      name = k == 1 ? "bushing.gap" : k == 2 ? "lateralFilm.minimumGap" : k == 3 ? "lateralFilm.contactForce" : "lateralFilm.asperityTorque"
      v = $col[name]
      if (n == 0 || v < lo[k]) lo[k] = v
      if (n == 0 || v > hi[k]) hi[k] = v
      sum[k] += v
    }
    n++; etav = $col["performance.volumetricEfficiency"]; torque = $col["performance.meanTorque"]
    lateral = $col["losses.meanLateralLeakage"]; drain = $col["losses.meanDrainLeakage"]; tilt = $col["bushing.tiltY"]
  }
  END {
    printf "\nLateral films under balanced bushings (over the last revolution: mean, min - max)\n"
    printf "  bushing gap                 %8.3f um, %.3f - %.3f (tilt towards the outlet %.1e rad)\n", 1e6 * sum[1] / n, 1e6 * lo[1], 1e6 * hi[1], tilt
    printf "  thinnest film               %8.3f um, %.3f - %.3f\n", 1e6 * sum[2] / n, 1e6 * lo[2], 1e6 * hi[2]
    printf "  asperity contact            %8.0f N, %.0f - %.0f; its friction %.3f N.m\n", sum[3] / n, lo[3], hi[3], sum[4] / n
    printf "  leakage across the teeth    %8.4f L/min, to the drain %.4f L/min\n", 6e4 * lateral, 6e4 * drain
    printf "  revolution mean torque      %8.3f N.m (eta_v %.2f %%)\n", torque, 100 * etav
  }' "$films_csv"
echo "Time series: $films_csv"
echo "Variables and parameters: $out/external_gear_pump_info.txt"

# The second part of the main job: the pump in a hydraulic circuit (tools/demo_circuit.sh).
"$root/tools/demo_circuit.sh"
