<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Forearm LQR controller" description="LQR feedback of the forearm plant's proprioceptor signals onto its biceps and triceps excitations, u = un − K (C⁻¹y − xn), designed at the operating point" version="0.1.0" instantiationToken="{c2d8e4a6-3b1f-4f7d-8e25-9a0b7c6d5e43}" generationTool="forearm (cargo xtask)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="forearm_lqr" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1"/>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="rad.s">
      <BaseUnit s="1" rad="1"/>
    </Unit>
    <Unit name="1/(rad.s)">
      <BaseUnit s="-1" rad="-1"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="s/rad">
      <BaseUnit s="1" rad="-1"/>
    </Unit>
    <Unit name="1/N">
      <BaseUnit kg="-1" m="-1" s="2"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Time" unit="s"/>
    <Float64Type name="Dimensionless" unit="1"/>
    <Float64Type name="Mass" unit="kg"/>
    <Float64Type name="Length" unit="m"/>
    <Float64Type name="MomentOfInertia" unit="kg.m2"/>
    <Float64Type name="Acceleration" unit="m/s2"/>
    <Float64Type name="Velocity" unit="m/s"/>
    <Float64Type name="TranslationalDampingConstant" unit="kg/s"/>
    <Float64Type name="Force" unit="N"/>
    <Float64Type name="Angle" unit="rad"/>
    <Float64Type name="AngularVelocity" unit="rad/s"/>
    <Float64Type name="IntegralWeight" unit="1/s2"/>
    <Float64Type name="AngleIntegral" unit="rad.s"/>
    <Float64Type name="GainPerAngleIntegral" unit="1/(rad.s)"/>
    <Float64Type name="GainPerAngle" unit="1/rad"/>
    <Float64Type name="GainPerAngularVelocity" unit="s/rad"/>
    <Float64Type name="GainPerForce" unit="1/N"/>
    <Float64Type name="GainPerVelocity" unit="s/m"/>
    <EnumerationType name="PassiveForceUnits" description="Scale of the parallel elastic force Fpe (3.25)">
      <Item name="newtons" value="1" description="Fpe in N, as the thesis's code adds it"/>
      <Item name="max_isometric_force" value="2" description="Fpe as a fraction of Fo, as the thesis's text reads"/>
    </EnumerationType>
    <EnumerationType name="HandInertia" description="Whether the hand mass adds to the moment of inertia">
      <Item name="ignored" value="1" description="gravity moment only, as (4.15)"/>
      <Item name="point_mass" value="2" description="also Mw l² in J (a deviation from the thesis)"/>
    </EnumerationType>
    <EnumerationType name="Geometry" description="Where the moment arms come from">
      <Item name="thesis" value="1" description="the thesis's separate fits of moment arms (4.2), (4.3) and paths (A.3), (A.4): its model"/>
      <Item name="consistent" value="2" description="one fit: the moment arms (4.2), (4.3), each path their integral: conservative"/>
    </EnumerationType>
    <EnumerationType name="Strategy" description="LQR state weight Q of Chapter VIII">
      <Item name="joint_position" value="1" description="Q(1,1) = 1/π, all else 0"/>
      <Item name="muscle_length" value="2" description="Q(1,1) = (r1(0)² + r2(0)²)/0.2, all else 0"/>
      <Item name="full_state" value="3" description="Q = CᵀC"/>
    </EnumerationType>
    <EnumerationType name="MovementGains" description="The feedback gains along a planned movement">
      <Item name="time_varying" value="1" description="the finite-horizon LQR of the linearisation along the plan (discrete Riccati recursion backward from the infinite-horizon design at its end)"/>
      <Item name="scheduled" value="2" description="the gain schedule's gains at the plan's angle (schedule.* grid)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes: tendons turning slack or taut, initialisation, resets"/>
    <Category name="logStatusWarning" description="Calls that returned fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi3Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi3Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi3Fatal"/>
    <Category name="logAll" description="Every call and every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="3.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="u1" valueReference="1" description="Biceps excitation u1 = un1 − K1 (x̂ − xn), limited to [u_min, u_max]" causality="output" variability="continuous" initial="calculated" declaredType="Dimensionless" min="0.0" max="1.0"/>
    <Float64 name="u2" valueReference="2" description="Triceps excitation u2 = un2 − K2 (x̂ − xn), limited to [u_min, u_max]" causality="output" variability="continuous" initial="calculated" declaredType="Dimensionless" min="0.0" max="1.0"/>
    <Float64 name="y1" valueReference="11" description="joint angle receptor, θ/π" causality="input" variability="continuous" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="y2" valueReference="12" description="joint velocity receptor, θ̇/10" causality="input" variability="continuous" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="y3" valueReference="13" description="biceps Golgi tendon organ, Ft1/6000" causality="input" variability="continuous" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="y4" valueReference="14" description="triceps Golgi tendon organ, Ft2/6000" causality="input" variability="continuous" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="y5" valueReference="15" description="biceps spindle, r1(0) θ/π − Ft1/Kt1(6000 N) + l̇m1/10" causality="input" variability="continuous" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="y6" valueReference="16" description="triceps spindle, r2(0) θ/π − Ft2/Kt2(6000 N) + l̇m2/10" causality="input" variability="continuous" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="y7" valueReference="17" description="biceps Renshaw cell, a1" causality="input" variability="continuous" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="y8" valueReference="18" description="triceps Renshaw cell, a2" causality="input" variability="continuous" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="forearm.mass" valueReference="100" description="Forearm mass m (Table 5.1)" causality="parameter" variability="fixed" initial="exact" declaredType="Mass" min="0.0" max="50.0" start="1.43"/>
    <Float64 name="forearm.length" valueReference="101" description="Forearm length l, elbow to hand (Table 5.1)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" max="2.0" start="0.333"/>
    <Float64 name="forearm.com_from_distal" valueReference="102" description="Distance c of the forearm's centre of mass from its distal end (Table 5.1)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" max="2.0" start="0.165"/>
    <Float64 name="forearm.inertia" valueReference="103" description="Moment of inertia I of the forearm about its centre of mass (Table 5.1)" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" min="0.0" max="10.0" start="0.0575"/>
    <Float64 name="gravity" valueReference="104" description="Gravitational acceleration g" causality="parameter" variability="fixed" initial="exact" declaredType="Acceleration" min="0.0" max="100.0" start="9.81"/>
    <Float64 name="hand_mass" valueReference="105" description="Mass Mw held in the hand (5 kg in Chapter V)" causality="parameter" variability="fixed" initial="exact" declaredType="Mass" min="0.0" max="500.0" start="0.0"/>
    <Float64 name="biceps.muscle_mass" valueReference="110" description="Muscle mass Mm of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact" declaredType="Mass" min="0.0" max="10.0" start="0.432"/>
    <Float64 name="biceps.optimal_length" valueReference="111" description="Optimal fibre length lo of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" max="1.0" start="0.15"/>
    <Float64 name="biceps.tendon_slack_length" valueReference="112" description="Tendon slack length lts of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" max="1.0" start="0.198"/>
    <Float64 name="biceps.max_velocity" valueReference="113" description="Maximal shortening velocity vmax of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" min="0.0" max="100.0" start="1.05"/>
    <Float64 name="biceps.damping" valueReference="114" description="Passive fibre viscosity Bm of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact" declaredType="TranslationalDampingConstant" min="0.0" max="100000.0" start="150.0"/>
    <Float64 name="biceps.max_isometric_force" valueReference="115" description="Maximal isometric force Fo of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact" declaredType="Force" min="0.0" max="100000.0" start="1950.0"/>
    <Float64 name="biceps.activation_time_constant" valueReference="116" description="Activation time constant τ of the biceps group (flexors) (3.3)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="10.0" start="0.01"/>
    <Float64 name="biceps.activation_ratio" valueReference="117" description="Ratio β of activation to deactivation time constant of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" max="1.0" start="0.2"/>
    <Float64 name="triceps.muscle_mass" valueReference="120" description="Muscle mass Mm of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact" declaredType="Mass" min="0.0" max="10.0" start="0.357"/>
    <Float64 name="triceps.optimal_length" valueReference="121" description="Optimal fibre length lo of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" max="1.0" start="0.102"/>
    <Float64 name="triceps.tendon_slack_length" valueReference="122" description="Tendon slack length lts of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" max="1.0" start="0.1793"/>
    <Float64 name="triceps.max_velocity" valueReference="123" description="Maximal shortening velocity vmax of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" min="0.0" max="100.0" start="0.714"/>
    <Float64 name="triceps.damping" valueReference="124" description="Passive fibre viscosity Bm of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact" declaredType="TranslationalDampingConstant" min="0.0" max="100000.0" start="150.0"/>
    <Float64 name="triceps.max_isometric_force" valueReference="125" description="Maximal isometric force Fo of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact" declaredType="Force" min="0.0" max="100000.0" start="2200.0"/>
    <Float64 name="triceps.activation_time_constant" valueReference="126" description="Activation time constant τ of the triceps (extensor) (3.3)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="10.0" start="0.01"/>
    <Float64 name="triceps.activation_ratio" valueReference="127" description="Ratio β of activation to deactivation time constant of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" max="1.0" start="0.2"/>
    <Enumeration name="passive_force_units" valueReference="201" description="Reading of the parallel elastic force" causality="parameter" variability="fixed" initial="exact" declaredType="PassiveForceUnits" start="1"/>
    <Enumeration name="hand_inertia" valueReference="202" description="Whether the hand mass adds inertia" causality="parameter" variability="fixed" initial="exact" declaredType="HandInertia" start="1"/>
    <Enumeration name="geometry" valueReference="203" description="Moment arms from the thesis's fits or from the paths (docs/reproduction.md, the geometry erratum)" causality="parameter" variability="fixed" initial="exact" declaredType="Geometry" start="1"/>
    <Enumeration name="strategy" valueReference="500" description="LQR strategy (Chapter VIII)" causality="parameter" variability="fixed" initial="exact" declaredType="Strategy" start="3"/>
    <Float64 name="r" valueReference="501" description="Scale r of the input weight R = r·diag(R1, R2)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" max="1000000.0" start="0.01"/>
    <Float64 name="R1" valueReference="502" description="Input weight of the biceps excitation" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" max="1000000000.0" start="100.0"/>
    <Float64 name="R2" valueReference="503" description="Input weight of the triceps excitation" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" max="1000000000.0" start="150.0"/>
    <Float64 name="u_min" valueReference="504" description="Lower limit of the excitations (excitation cannot be negative)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="u_max" valueReference="505" description="Upper limit of the excitations" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" max="1.0" start="1.0"/>
    <Float64 name="operating_angle" valueReference="506" description="Forearm angle θn of the operating point held (0: horizontal, the thesis's)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    <Float64 name="reference.angle" valueReference="540" description="Reference angle θr that the controller follows when tracking or scheduling is true (ignored otherwise); with scheduling, clamped with a warning to [schedule.min_angle, schedule.max_angle]" causality="input" variability="continuous" declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    <Float64 name="reference.velocity" valueReference="541" description="Reference angular velocity θ̇r, the target of θ̇ when tracking or scheduling (leave at 0 for a reference whose derivative is unknown)" causality="input" variability="continuous" declaredType="AngularVelocity" min="-50.0" max="50.0" start="0.0"/>
    <Boolean name="tracking" valueReference="542" description="Follow reference.angle and reference.velocity rather than hold operating_angle, with the design of operating_angle (scheduling follows the reference whatever this is)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="integral_action" valueReference="543" description="Integral action (LQI): the angle error's integral ξ = ∫(θ − θr) dt is a controller state, fed back with the gains K_integral of the augmented design; it stops integrating while every excitation it moves is held at u_min or u_max (anti-windup)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="integral_weight" valueReference="544" description="Weight of ξ in the LQI cost relative to the strategy's weight of θ: Q_ξ = integral_weight·Q(1,1), &gt; 0" causality="parameter" variability="fixed" initial="exact" declaredType="IntegralWeight" min="0.0" max="1000000.0" start="1000.0"/>
    <Boolean name="scheduling" valueReference="545" description="Gain scheduling: the operating point, the holding excitations and the gains follow reference.angle, interpolated (cubic spline) between the designs of schedule.points angles from schedule.min_angle to schedule.max_angle, made at initialization (for the plant's parameters and geometry: set them on the controller too)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="schedule.min_angle" valueReference="546" description="First angle of the schedule's grid (the nominal forearm has operating points over [-1.004, 1.707] rad, [-0.945, 1.691] rad with geometry = consistent)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="-0.85"/>
    <Float64 name="schedule.max_angle" valueReference="547" description="Last angle of the schedule's grid" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="1.25"/>
    <Int64 name="schedule.points" valueReference="548" description="Number of angles of the schedule's grid, evenly spaced; the calculated parameters schedule[j].* have room for 48, those beyond schedule.points repeat the last point, and without scheduling every point is the design of operating_angle" causality="parameter" variability="fixed" initial="exact" min="2" max="48" start="43"/>
    <Boolean name="feedforward" valueReference="549" description="With scheduling, feed forward the holding excitations un(θr) of the scheduled operating point; false: un of operating_angle, the feedback supplying the rest" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="feedback_delay" valueReference="550" description="Feedback delay: the law acts on the signals y as they were this long ago (exact at multiples of the communication step, linearly interpolated between communication points otherwise; before the start, the signals at the start)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" max="0.2" start="0.0"/>
    <Boolean name="predictor" valueReference="551" description="With a feedback delay, predict the present state from the delayed signals with the linear model of operating_angle and the excitations sent since (a model-based predictor)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="angle_error_integral" valueReference="552" description="The controller's state ξ = ∫(θ − θr) dt of the integral action (0 without it)" causality="output" variability="continuous" initial="calculated" declaredType="AngleIntegral"/>
    <Boolean name="model_following" valueReference="553" description="With integral action, a two-degree-of-freedom design: the controller runs an internal model of the nominal loop (the plant's equations with the controller's parameters, started at the first signals, under the law without integral action: state xm, excitation um), acts about it, u = um − K (x̂ − xm) − Kξ ξ, and integrates θ − θm: an arm the model predicts responds as without integral action, and ξ gathers only what the model does not predict" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <String name="movement.file" valueReference="554" description="Path of a planned movement to play (the CSV of `cargo xtask optimize`: time, the excitations, the plant's states): read at the end of initialization, checked against this muscle set, and tracked about its states with its excitations fed forward (with integral_action, of θ − θ_plan; tracking, scheduling, model_following and predictor are refused with it); empty: no movement" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="movement.start_time" valueReference="555" description="Simulation time at which the plan's first row plays; before it the plan's first row is held, after its last row the last row, with its final gain" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Enumeration name="movement.gains" valueReference="556" description="The feedback gains along the plan" causality="parameter" variability="fixed" initial="exact" declaredType="MovementGains" start="1"/>
    <Float64 name="K_integral[1]" valueReference="560" description="LQI gain Kξ of the biceps excitation on ξ (0 without integral action)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="K_integral[2]" valueReference="561" description="LQI gain Kξ of the triceps excitation on ξ (0 without integral action)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="K[1,1]" valueReference="600" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="K[1,2]" valueReference="601" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="K[1,3]" valueReference="602" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="K[1,4]" valueReference="603" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="K[1,5]" valueReference="604" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="K[1,6]" valueReference="605" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="K[1,7]" valueReference="606" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="K[1,8]" valueReference="607" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="K[2,1]" valueReference="608" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="K[2,2]" valueReference="609" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="K[2,3]" valueReference="610" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="K[2,4]" valueReference="611" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="K[2,5]" valueReference="612" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="K[2,6]" valueReference="613" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="K[2,7]" valueReference="614" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="K[2,8]" valueReference="615" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="x_op[1]" valueReference="620" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="x_op[2]" valueReference="621" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="x_op[3]" valueReference="622" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="x_op[4]" valueReference="623" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="x_op[5]" valueReference="624" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="x_op[6]" valueReference="625" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="x_op[7]" valueReference="626" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="x_op[8]" valueReference="627" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="u_op[1]" valueReference="630" description="Operating point excitation un1 of the biceps" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="u_op[2]" valueReference="631" description="Operating point excitation un2 of the triceps" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[1].angle" valueReference="1010000" description="Angle of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[1].u_op[1]" valueReference="1010101" description="Holding excitation of the biceps of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[1].u_op[2]" valueReference="1010102" description="Holding excitation of the triceps of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[1].K_integral[1]" valueReference="1010201" description="LQI gain Kξ of the biceps of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[1].K_integral[2]" valueReference="1010202" description="LQI gain Kξ of the triceps of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[1].x_op[1]" valueReference="1010301" description="Operating state θ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[1].x_op[2]" valueReference="1010302" description="Operating state θ̇ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[1].x_op[3]" valueReference="1010303" description="Operating state Ft1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[1].x_op[4]" valueReference="1010304" description="Operating state Ft2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[1].x_op[5]" valueReference="1010305" description="Operating state l̇m1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[1].x_op[6]" valueReference="1010306" description="Operating state l̇m2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[1].x_op[7]" valueReference="1010307" description="Operating state a1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[1].x_op[8]" valueReference="1010308" description="Operating state a2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[1].K[1,1]" valueReference="1011101" description="Gain of the biceps on θ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[1].K[1,2]" valueReference="1011102" description="Gain of the biceps on θ̇ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[1].K[1,3]" valueReference="1011103" description="Gain of the biceps on Ft1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[1].K[1,4]" valueReference="1011104" description="Gain of the biceps on Ft2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[1].K[1,5]" valueReference="1011105" description="Gain of the biceps on l̇m1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[1].K[1,6]" valueReference="1011106" description="Gain of the biceps on l̇m2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[1].K[1,7]" valueReference="1011107" description="Gain of the biceps on a1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[1].K[1,8]" valueReference="1011108" description="Gain of the biceps on a2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[1].K[2,1]" valueReference="1011201" description="Gain of the triceps on θ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[1].K[2,2]" valueReference="1011202" description="Gain of the triceps on θ̇ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[1].K[2,3]" valueReference="1011203" description="Gain of the triceps on Ft1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[1].K[2,4]" valueReference="1011204" description="Gain of the triceps on Ft2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[1].K[2,5]" valueReference="1011205" description="Gain of the triceps on l̇m1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[1].K[2,6]" valueReference="1011206" description="Gain of the triceps on l̇m2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[1].K[2,7]" valueReference="1011207" description="Gain of the triceps on a1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[1].K[2,8]" valueReference="1011208" description="Gain of the triceps on a2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[2].angle" valueReference="1020000" description="Angle of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[2].u_op[1]" valueReference="1020101" description="Holding excitation of the biceps of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[2].u_op[2]" valueReference="1020102" description="Holding excitation of the triceps of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[2].K_integral[1]" valueReference="1020201" description="LQI gain Kξ of the biceps of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[2].K_integral[2]" valueReference="1020202" description="LQI gain Kξ of the triceps of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[2].x_op[1]" valueReference="1020301" description="Operating state θ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[2].x_op[2]" valueReference="1020302" description="Operating state θ̇ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[2].x_op[3]" valueReference="1020303" description="Operating state Ft1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[2].x_op[4]" valueReference="1020304" description="Operating state Ft2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[2].x_op[5]" valueReference="1020305" description="Operating state l̇m1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[2].x_op[6]" valueReference="1020306" description="Operating state l̇m2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[2].x_op[7]" valueReference="1020307" description="Operating state a1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[2].x_op[8]" valueReference="1020308" description="Operating state a2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[2].K[1,1]" valueReference="1021101" description="Gain of the biceps on θ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[2].K[1,2]" valueReference="1021102" description="Gain of the biceps on θ̇ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[2].K[1,3]" valueReference="1021103" description="Gain of the biceps on Ft1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[2].K[1,4]" valueReference="1021104" description="Gain of the biceps on Ft2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[2].K[1,5]" valueReference="1021105" description="Gain of the biceps on l̇m1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[2].K[1,6]" valueReference="1021106" description="Gain of the biceps on l̇m2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[2].K[1,7]" valueReference="1021107" description="Gain of the biceps on a1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[2].K[1,8]" valueReference="1021108" description="Gain of the biceps on a2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[2].K[2,1]" valueReference="1021201" description="Gain of the triceps on θ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[2].K[2,2]" valueReference="1021202" description="Gain of the triceps on θ̇ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[2].K[2,3]" valueReference="1021203" description="Gain of the triceps on Ft1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[2].K[2,4]" valueReference="1021204" description="Gain of the triceps on Ft2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[2].K[2,5]" valueReference="1021205" description="Gain of the triceps on l̇m1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[2].K[2,6]" valueReference="1021206" description="Gain of the triceps on l̇m2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[2].K[2,7]" valueReference="1021207" description="Gain of the triceps on a1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[2].K[2,8]" valueReference="1021208" description="Gain of the triceps on a2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[3].angle" valueReference="1030000" description="Angle of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[3].u_op[1]" valueReference="1030101" description="Holding excitation of the biceps of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[3].u_op[2]" valueReference="1030102" description="Holding excitation of the triceps of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[3].K_integral[1]" valueReference="1030201" description="LQI gain Kξ of the biceps of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[3].K_integral[2]" valueReference="1030202" description="LQI gain Kξ of the triceps of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[3].x_op[1]" valueReference="1030301" description="Operating state θ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[3].x_op[2]" valueReference="1030302" description="Operating state θ̇ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[3].x_op[3]" valueReference="1030303" description="Operating state Ft1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[3].x_op[4]" valueReference="1030304" description="Operating state Ft2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[3].x_op[5]" valueReference="1030305" description="Operating state l̇m1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[3].x_op[6]" valueReference="1030306" description="Operating state l̇m2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[3].x_op[7]" valueReference="1030307" description="Operating state a1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[3].x_op[8]" valueReference="1030308" description="Operating state a2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[3].K[1,1]" valueReference="1031101" description="Gain of the biceps on θ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[3].K[1,2]" valueReference="1031102" description="Gain of the biceps on θ̇ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[3].K[1,3]" valueReference="1031103" description="Gain of the biceps on Ft1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[3].K[1,4]" valueReference="1031104" description="Gain of the biceps on Ft2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[3].K[1,5]" valueReference="1031105" description="Gain of the biceps on l̇m1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[3].K[1,6]" valueReference="1031106" description="Gain of the biceps on l̇m2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[3].K[1,7]" valueReference="1031107" description="Gain of the biceps on a1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[3].K[1,8]" valueReference="1031108" description="Gain of the biceps on a2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[3].K[2,1]" valueReference="1031201" description="Gain of the triceps on θ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[3].K[2,2]" valueReference="1031202" description="Gain of the triceps on θ̇ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[3].K[2,3]" valueReference="1031203" description="Gain of the triceps on Ft1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[3].K[2,4]" valueReference="1031204" description="Gain of the triceps on Ft2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[3].K[2,5]" valueReference="1031205" description="Gain of the triceps on l̇m1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[3].K[2,6]" valueReference="1031206" description="Gain of the triceps on l̇m2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[3].K[2,7]" valueReference="1031207" description="Gain of the triceps on a1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[3].K[2,8]" valueReference="1031208" description="Gain of the triceps on a2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[4].angle" valueReference="1040000" description="Angle of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[4].u_op[1]" valueReference="1040101" description="Holding excitation of the biceps of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[4].u_op[2]" valueReference="1040102" description="Holding excitation of the triceps of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[4].K_integral[1]" valueReference="1040201" description="LQI gain Kξ of the biceps of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[4].K_integral[2]" valueReference="1040202" description="LQI gain Kξ of the triceps of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[4].x_op[1]" valueReference="1040301" description="Operating state θ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[4].x_op[2]" valueReference="1040302" description="Operating state θ̇ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[4].x_op[3]" valueReference="1040303" description="Operating state Ft1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[4].x_op[4]" valueReference="1040304" description="Operating state Ft2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[4].x_op[5]" valueReference="1040305" description="Operating state l̇m1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[4].x_op[6]" valueReference="1040306" description="Operating state l̇m2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[4].x_op[7]" valueReference="1040307" description="Operating state a1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[4].x_op[8]" valueReference="1040308" description="Operating state a2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[4].K[1,1]" valueReference="1041101" description="Gain of the biceps on θ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[4].K[1,2]" valueReference="1041102" description="Gain of the biceps on θ̇ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[4].K[1,3]" valueReference="1041103" description="Gain of the biceps on Ft1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[4].K[1,4]" valueReference="1041104" description="Gain of the biceps on Ft2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[4].K[1,5]" valueReference="1041105" description="Gain of the biceps on l̇m1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[4].K[1,6]" valueReference="1041106" description="Gain of the biceps on l̇m2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[4].K[1,7]" valueReference="1041107" description="Gain of the biceps on a1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[4].K[1,8]" valueReference="1041108" description="Gain of the biceps on a2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[4].K[2,1]" valueReference="1041201" description="Gain of the triceps on θ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[4].K[2,2]" valueReference="1041202" description="Gain of the triceps on θ̇ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[4].K[2,3]" valueReference="1041203" description="Gain of the triceps on Ft1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[4].K[2,4]" valueReference="1041204" description="Gain of the triceps on Ft2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[4].K[2,5]" valueReference="1041205" description="Gain of the triceps on l̇m1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[4].K[2,6]" valueReference="1041206" description="Gain of the triceps on l̇m2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[4].K[2,7]" valueReference="1041207" description="Gain of the triceps on a1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[4].K[2,8]" valueReference="1041208" description="Gain of the triceps on a2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[5].angle" valueReference="1050000" description="Angle of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[5].u_op[1]" valueReference="1050101" description="Holding excitation of the biceps of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[5].u_op[2]" valueReference="1050102" description="Holding excitation of the triceps of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[5].K_integral[1]" valueReference="1050201" description="LQI gain Kξ of the biceps of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[5].K_integral[2]" valueReference="1050202" description="LQI gain Kξ of the triceps of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[5].x_op[1]" valueReference="1050301" description="Operating state θ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[5].x_op[2]" valueReference="1050302" description="Operating state θ̇ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[5].x_op[3]" valueReference="1050303" description="Operating state Ft1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[5].x_op[4]" valueReference="1050304" description="Operating state Ft2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[5].x_op[5]" valueReference="1050305" description="Operating state l̇m1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[5].x_op[6]" valueReference="1050306" description="Operating state l̇m2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[5].x_op[7]" valueReference="1050307" description="Operating state a1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[5].x_op[8]" valueReference="1050308" description="Operating state a2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[5].K[1,1]" valueReference="1051101" description="Gain of the biceps on θ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[5].K[1,2]" valueReference="1051102" description="Gain of the biceps on θ̇ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[5].K[1,3]" valueReference="1051103" description="Gain of the biceps on Ft1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[5].K[1,4]" valueReference="1051104" description="Gain of the biceps on Ft2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[5].K[1,5]" valueReference="1051105" description="Gain of the biceps on l̇m1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[5].K[1,6]" valueReference="1051106" description="Gain of the biceps on l̇m2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[5].K[1,7]" valueReference="1051107" description="Gain of the biceps on a1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[5].K[1,8]" valueReference="1051108" description="Gain of the biceps on a2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[5].K[2,1]" valueReference="1051201" description="Gain of the triceps on θ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[5].K[2,2]" valueReference="1051202" description="Gain of the triceps on θ̇ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[5].K[2,3]" valueReference="1051203" description="Gain of the triceps on Ft1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[5].K[2,4]" valueReference="1051204" description="Gain of the triceps on Ft2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[5].K[2,5]" valueReference="1051205" description="Gain of the triceps on l̇m1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[5].K[2,6]" valueReference="1051206" description="Gain of the triceps on l̇m2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[5].K[2,7]" valueReference="1051207" description="Gain of the triceps on a1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[5].K[2,8]" valueReference="1051208" description="Gain of the triceps on a2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[6].angle" valueReference="1060000" description="Angle of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[6].u_op[1]" valueReference="1060101" description="Holding excitation of the biceps of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[6].u_op[2]" valueReference="1060102" description="Holding excitation of the triceps of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[6].K_integral[1]" valueReference="1060201" description="LQI gain Kξ of the biceps of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[6].K_integral[2]" valueReference="1060202" description="LQI gain Kξ of the triceps of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[6].x_op[1]" valueReference="1060301" description="Operating state θ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[6].x_op[2]" valueReference="1060302" description="Operating state θ̇ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[6].x_op[3]" valueReference="1060303" description="Operating state Ft1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[6].x_op[4]" valueReference="1060304" description="Operating state Ft2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[6].x_op[5]" valueReference="1060305" description="Operating state l̇m1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[6].x_op[6]" valueReference="1060306" description="Operating state l̇m2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[6].x_op[7]" valueReference="1060307" description="Operating state a1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[6].x_op[8]" valueReference="1060308" description="Operating state a2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[6].K[1,1]" valueReference="1061101" description="Gain of the biceps on θ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[6].K[1,2]" valueReference="1061102" description="Gain of the biceps on θ̇ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[6].K[1,3]" valueReference="1061103" description="Gain of the biceps on Ft1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[6].K[1,4]" valueReference="1061104" description="Gain of the biceps on Ft2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[6].K[1,5]" valueReference="1061105" description="Gain of the biceps on l̇m1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[6].K[1,6]" valueReference="1061106" description="Gain of the biceps on l̇m2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[6].K[1,7]" valueReference="1061107" description="Gain of the biceps on a1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[6].K[1,8]" valueReference="1061108" description="Gain of the biceps on a2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[6].K[2,1]" valueReference="1061201" description="Gain of the triceps on θ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[6].K[2,2]" valueReference="1061202" description="Gain of the triceps on θ̇ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[6].K[2,3]" valueReference="1061203" description="Gain of the triceps on Ft1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[6].K[2,4]" valueReference="1061204" description="Gain of the triceps on Ft2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[6].K[2,5]" valueReference="1061205" description="Gain of the triceps on l̇m1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[6].K[2,6]" valueReference="1061206" description="Gain of the triceps on l̇m2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[6].K[2,7]" valueReference="1061207" description="Gain of the triceps on a1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[6].K[2,8]" valueReference="1061208" description="Gain of the triceps on a2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[7].angle" valueReference="1070000" description="Angle of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[7].u_op[1]" valueReference="1070101" description="Holding excitation of the biceps of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[7].u_op[2]" valueReference="1070102" description="Holding excitation of the triceps of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[7].K_integral[1]" valueReference="1070201" description="LQI gain Kξ of the biceps of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[7].K_integral[2]" valueReference="1070202" description="LQI gain Kξ of the triceps of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[7].x_op[1]" valueReference="1070301" description="Operating state θ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[7].x_op[2]" valueReference="1070302" description="Operating state θ̇ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[7].x_op[3]" valueReference="1070303" description="Operating state Ft1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[7].x_op[4]" valueReference="1070304" description="Operating state Ft2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[7].x_op[5]" valueReference="1070305" description="Operating state l̇m1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[7].x_op[6]" valueReference="1070306" description="Operating state l̇m2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[7].x_op[7]" valueReference="1070307" description="Operating state a1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[7].x_op[8]" valueReference="1070308" description="Operating state a2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[7].K[1,1]" valueReference="1071101" description="Gain of the biceps on θ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[7].K[1,2]" valueReference="1071102" description="Gain of the biceps on θ̇ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[7].K[1,3]" valueReference="1071103" description="Gain of the biceps on Ft1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[7].K[1,4]" valueReference="1071104" description="Gain of the biceps on Ft2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[7].K[1,5]" valueReference="1071105" description="Gain of the biceps on l̇m1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[7].K[1,6]" valueReference="1071106" description="Gain of the biceps on l̇m2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[7].K[1,7]" valueReference="1071107" description="Gain of the biceps on a1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[7].K[1,8]" valueReference="1071108" description="Gain of the biceps on a2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[7].K[2,1]" valueReference="1071201" description="Gain of the triceps on θ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[7].K[2,2]" valueReference="1071202" description="Gain of the triceps on θ̇ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[7].K[2,3]" valueReference="1071203" description="Gain of the triceps on Ft1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[7].K[2,4]" valueReference="1071204" description="Gain of the triceps on Ft2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[7].K[2,5]" valueReference="1071205" description="Gain of the triceps on l̇m1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[7].K[2,6]" valueReference="1071206" description="Gain of the triceps on l̇m2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[7].K[2,7]" valueReference="1071207" description="Gain of the triceps on a1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[7].K[2,8]" valueReference="1071208" description="Gain of the triceps on a2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[8].angle" valueReference="1080000" description="Angle of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[8].u_op[1]" valueReference="1080101" description="Holding excitation of the biceps of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[8].u_op[2]" valueReference="1080102" description="Holding excitation of the triceps of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[8].K_integral[1]" valueReference="1080201" description="LQI gain Kξ of the biceps of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[8].K_integral[2]" valueReference="1080202" description="LQI gain Kξ of the triceps of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[8].x_op[1]" valueReference="1080301" description="Operating state θ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[8].x_op[2]" valueReference="1080302" description="Operating state θ̇ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[8].x_op[3]" valueReference="1080303" description="Operating state Ft1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[8].x_op[4]" valueReference="1080304" description="Operating state Ft2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[8].x_op[5]" valueReference="1080305" description="Operating state l̇m1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[8].x_op[6]" valueReference="1080306" description="Operating state l̇m2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[8].x_op[7]" valueReference="1080307" description="Operating state a1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[8].x_op[8]" valueReference="1080308" description="Operating state a2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[8].K[1,1]" valueReference="1081101" description="Gain of the biceps on θ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[8].K[1,2]" valueReference="1081102" description="Gain of the biceps on θ̇ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[8].K[1,3]" valueReference="1081103" description="Gain of the biceps on Ft1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[8].K[1,4]" valueReference="1081104" description="Gain of the biceps on Ft2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[8].K[1,5]" valueReference="1081105" description="Gain of the biceps on l̇m1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[8].K[1,6]" valueReference="1081106" description="Gain of the biceps on l̇m2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[8].K[1,7]" valueReference="1081107" description="Gain of the biceps on a1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[8].K[1,8]" valueReference="1081108" description="Gain of the biceps on a2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[8].K[2,1]" valueReference="1081201" description="Gain of the triceps on θ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[8].K[2,2]" valueReference="1081202" description="Gain of the triceps on θ̇ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[8].K[2,3]" valueReference="1081203" description="Gain of the triceps on Ft1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[8].K[2,4]" valueReference="1081204" description="Gain of the triceps on Ft2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[8].K[2,5]" valueReference="1081205" description="Gain of the triceps on l̇m1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[8].K[2,6]" valueReference="1081206" description="Gain of the triceps on l̇m2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[8].K[2,7]" valueReference="1081207" description="Gain of the triceps on a1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[8].K[2,8]" valueReference="1081208" description="Gain of the triceps on a2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[9].angle" valueReference="1090000" description="Angle of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[9].u_op[1]" valueReference="1090101" description="Holding excitation of the biceps of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[9].u_op[2]" valueReference="1090102" description="Holding excitation of the triceps of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[9].K_integral[1]" valueReference="1090201" description="LQI gain Kξ of the biceps of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[9].K_integral[2]" valueReference="1090202" description="LQI gain Kξ of the triceps of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[9].x_op[1]" valueReference="1090301" description="Operating state θ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[9].x_op[2]" valueReference="1090302" description="Operating state θ̇ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[9].x_op[3]" valueReference="1090303" description="Operating state Ft1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[9].x_op[4]" valueReference="1090304" description="Operating state Ft2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[9].x_op[5]" valueReference="1090305" description="Operating state l̇m1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[9].x_op[6]" valueReference="1090306" description="Operating state l̇m2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[9].x_op[7]" valueReference="1090307" description="Operating state a1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[9].x_op[8]" valueReference="1090308" description="Operating state a2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[9].K[1,1]" valueReference="1091101" description="Gain of the biceps on θ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[9].K[1,2]" valueReference="1091102" description="Gain of the biceps on θ̇ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[9].K[1,3]" valueReference="1091103" description="Gain of the biceps on Ft1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[9].K[1,4]" valueReference="1091104" description="Gain of the biceps on Ft2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[9].K[1,5]" valueReference="1091105" description="Gain of the biceps on l̇m1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[9].K[1,6]" valueReference="1091106" description="Gain of the biceps on l̇m2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[9].K[1,7]" valueReference="1091107" description="Gain of the biceps on a1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[9].K[1,8]" valueReference="1091108" description="Gain of the biceps on a2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[9].K[2,1]" valueReference="1091201" description="Gain of the triceps on θ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[9].K[2,2]" valueReference="1091202" description="Gain of the triceps on θ̇ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[9].K[2,3]" valueReference="1091203" description="Gain of the triceps on Ft1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[9].K[2,4]" valueReference="1091204" description="Gain of the triceps on Ft2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[9].K[2,5]" valueReference="1091205" description="Gain of the triceps on l̇m1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[9].K[2,6]" valueReference="1091206" description="Gain of the triceps on l̇m2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[9].K[2,7]" valueReference="1091207" description="Gain of the triceps on a1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[9].K[2,8]" valueReference="1091208" description="Gain of the triceps on a2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[10].angle" valueReference="1100000" description="Angle of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[10].u_op[1]" valueReference="1100101" description="Holding excitation of the biceps of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[10].u_op[2]" valueReference="1100102" description="Holding excitation of the triceps of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[10].K_integral[1]" valueReference="1100201" description="LQI gain Kξ of the biceps of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[10].K_integral[2]" valueReference="1100202" description="LQI gain Kξ of the triceps of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[10].x_op[1]" valueReference="1100301" description="Operating state θ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[10].x_op[2]" valueReference="1100302" description="Operating state θ̇ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[10].x_op[3]" valueReference="1100303" description="Operating state Ft1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[10].x_op[4]" valueReference="1100304" description="Operating state Ft2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[10].x_op[5]" valueReference="1100305" description="Operating state l̇m1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[10].x_op[6]" valueReference="1100306" description="Operating state l̇m2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[10].x_op[7]" valueReference="1100307" description="Operating state a1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[10].x_op[8]" valueReference="1100308" description="Operating state a2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[10].K[1,1]" valueReference="1101101" description="Gain of the biceps on θ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[10].K[1,2]" valueReference="1101102" description="Gain of the biceps on θ̇ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[10].K[1,3]" valueReference="1101103" description="Gain of the biceps on Ft1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[10].K[1,4]" valueReference="1101104" description="Gain of the biceps on Ft2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[10].K[1,5]" valueReference="1101105" description="Gain of the biceps on l̇m1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[10].K[1,6]" valueReference="1101106" description="Gain of the biceps on l̇m2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[10].K[1,7]" valueReference="1101107" description="Gain of the biceps on a1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[10].K[1,8]" valueReference="1101108" description="Gain of the biceps on a2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[10].K[2,1]" valueReference="1101201" description="Gain of the triceps on θ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[10].K[2,2]" valueReference="1101202" description="Gain of the triceps on θ̇ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[10].K[2,3]" valueReference="1101203" description="Gain of the triceps on Ft1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[10].K[2,4]" valueReference="1101204" description="Gain of the triceps on Ft2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[10].K[2,5]" valueReference="1101205" description="Gain of the triceps on l̇m1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[10].K[2,6]" valueReference="1101206" description="Gain of the triceps on l̇m2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[10].K[2,7]" valueReference="1101207" description="Gain of the triceps on a1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[10].K[2,8]" valueReference="1101208" description="Gain of the triceps on a2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[11].angle" valueReference="1110000" description="Angle of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[11].u_op[1]" valueReference="1110101" description="Holding excitation of the biceps of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[11].u_op[2]" valueReference="1110102" description="Holding excitation of the triceps of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[11].K_integral[1]" valueReference="1110201" description="LQI gain Kξ of the biceps of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[11].K_integral[2]" valueReference="1110202" description="LQI gain Kξ of the triceps of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[11].x_op[1]" valueReference="1110301" description="Operating state θ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[11].x_op[2]" valueReference="1110302" description="Operating state θ̇ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[11].x_op[3]" valueReference="1110303" description="Operating state Ft1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[11].x_op[4]" valueReference="1110304" description="Operating state Ft2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[11].x_op[5]" valueReference="1110305" description="Operating state l̇m1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[11].x_op[6]" valueReference="1110306" description="Operating state l̇m2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[11].x_op[7]" valueReference="1110307" description="Operating state a1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[11].x_op[8]" valueReference="1110308" description="Operating state a2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[11].K[1,1]" valueReference="1111101" description="Gain of the biceps on θ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[11].K[1,2]" valueReference="1111102" description="Gain of the biceps on θ̇ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[11].K[1,3]" valueReference="1111103" description="Gain of the biceps on Ft1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[11].K[1,4]" valueReference="1111104" description="Gain of the biceps on Ft2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[11].K[1,5]" valueReference="1111105" description="Gain of the biceps on l̇m1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[11].K[1,6]" valueReference="1111106" description="Gain of the biceps on l̇m2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[11].K[1,7]" valueReference="1111107" description="Gain of the biceps on a1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[11].K[1,8]" valueReference="1111108" description="Gain of the biceps on a2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[11].K[2,1]" valueReference="1111201" description="Gain of the triceps on θ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[11].K[2,2]" valueReference="1111202" description="Gain of the triceps on θ̇ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[11].K[2,3]" valueReference="1111203" description="Gain of the triceps on Ft1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[11].K[2,4]" valueReference="1111204" description="Gain of the triceps on Ft2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[11].K[2,5]" valueReference="1111205" description="Gain of the triceps on l̇m1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[11].K[2,6]" valueReference="1111206" description="Gain of the triceps on l̇m2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[11].K[2,7]" valueReference="1111207" description="Gain of the triceps on a1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[11].K[2,8]" valueReference="1111208" description="Gain of the triceps on a2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[12].angle" valueReference="1120000" description="Angle of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[12].u_op[1]" valueReference="1120101" description="Holding excitation of the biceps of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[12].u_op[2]" valueReference="1120102" description="Holding excitation of the triceps of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[12].K_integral[1]" valueReference="1120201" description="LQI gain Kξ of the biceps of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[12].K_integral[2]" valueReference="1120202" description="LQI gain Kξ of the triceps of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[12].x_op[1]" valueReference="1120301" description="Operating state θ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[12].x_op[2]" valueReference="1120302" description="Operating state θ̇ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[12].x_op[3]" valueReference="1120303" description="Operating state Ft1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[12].x_op[4]" valueReference="1120304" description="Operating state Ft2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[12].x_op[5]" valueReference="1120305" description="Operating state l̇m1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[12].x_op[6]" valueReference="1120306" description="Operating state l̇m2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[12].x_op[7]" valueReference="1120307" description="Operating state a1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[12].x_op[8]" valueReference="1120308" description="Operating state a2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[12].K[1,1]" valueReference="1121101" description="Gain of the biceps on θ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[12].K[1,2]" valueReference="1121102" description="Gain of the biceps on θ̇ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[12].K[1,3]" valueReference="1121103" description="Gain of the biceps on Ft1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[12].K[1,4]" valueReference="1121104" description="Gain of the biceps on Ft2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[12].K[1,5]" valueReference="1121105" description="Gain of the biceps on l̇m1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[12].K[1,6]" valueReference="1121106" description="Gain of the biceps on l̇m2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[12].K[1,7]" valueReference="1121107" description="Gain of the biceps on a1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[12].K[1,8]" valueReference="1121108" description="Gain of the biceps on a2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[12].K[2,1]" valueReference="1121201" description="Gain of the triceps on θ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[12].K[2,2]" valueReference="1121202" description="Gain of the triceps on θ̇ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[12].K[2,3]" valueReference="1121203" description="Gain of the triceps on Ft1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[12].K[2,4]" valueReference="1121204" description="Gain of the triceps on Ft2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[12].K[2,5]" valueReference="1121205" description="Gain of the triceps on l̇m1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[12].K[2,6]" valueReference="1121206" description="Gain of the triceps on l̇m2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[12].K[2,7]" valueReference="1121207" description="Gain of the triceps on a1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[12].K[2,8]" valueReference="1121208" description="Gain of the triceps on a2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[13].angle" valueReference="1130000" description="Angle of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[13].u_op[1]" valueReference="1130101" description="Holding excitation of the biceps of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[13].u_op[2]" valueReference="1130102" description="Holding excitation of the triceps of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[13].K_integral[1]" valueReference="1130201" description="LQI gain Kξ of the biceps of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[13].K_integral[2]" valueReference="1130202" description="LQI gain Kξ of the triceps of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[13].x_op[1]" valueReference="1130301" description="Operating state θ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[13].x_op[2]" valueReference="1130302" description="Operating state θ̇ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[13].x_op[3]" valueReference="1130303" description="Operating state Ft1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[13].x_op[4]" valueReference="1130304" description="Operating state Ft2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[13].x_op[5]" valueReference="1130305" description="Operating state l̇m1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[13].x_op[6]" valueReference="1130306" description="Operating state l̇m2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[13].x_op[7]" valueReference="1130307" description="Operating state a1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[13].x_op[8]" valueReference="1130308" description="Operating state a2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[13].K[1,1]" valueReference="1131101" description="Gain of the biceps on θ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[13].K[1,2]" valueReference="1131102" description="Gain of the biceps on θ̇ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[13].K[1,3]" valueReference="1131103" description="Gain of the biceps on Ft1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[13].K[1,4]" valueReference="1131104" description="Gain of the biceps on Ft2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[13].K[1,5]" valueReference="1131105" description="Gain of the biceps on l̇m1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[13].K[1,6]" valueReference="1131106" description="Gain of the biceps on l̇m2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[13].K[1,7]" valueReference="1131107" description="Gain of the biceps on a1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[13].K[1,8]" valueReference="1131108" description="Gain of the biceps on a2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[13].K[2,1]" valueReference="1131201" description="Gain of the triceps on θ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[13].K[2,2]" valueReference="1131202" description="Gain of the triceps on θ̇ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[13].K[2,3]" valueReference="1131203" description="Gain of the triceps on Ft1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[13].K[2,4]" valueReference="1131204" description="Gain of the triceps on Ft2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[13].K[2,5]" valueReference="1131205" description="Gain of the triceps on l̇m1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[13].K[2,6]" valueReference="1131206" description="Gain of the triceps on l̇m2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[13].K[2,7]" valueReference="1131207" description="Gain of the triceps on a1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[13].K[2,8]" valueReference="1131208" description="Gain of the triceps on a2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[14].angle" valueReference="1140000" description="Angle of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[14].u_op[1]" valueReference="1140101" description="Holding excitation of the biceps of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[14].u_op[2]" valueReference="1140102" description="Holding excitation of the triceps of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[14].K_integral[1]" valueReference="1140201" description="LQI gain Kξ of the biceps of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[14].K_integral[2]" valueReference="1140202" description="LQI gain Kξ of the triceps of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[14].x_op[1]" valueReference="1140301" description="Operating state θ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[14].x_op[2]" valueReference="1140302" description="Operating state θ̇ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[14].x_op[3]" valueReference="1140303" description="Operating state Ft1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[14].x_op[4]" valueReference="1140304" description="Operating state Ft2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[14].x_op[5]" valueReference="1140305" description="Operating state l̇m1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[14].x_op[6]" valueReference="1140306" description="Operating state l̇m2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[14].x_op[7]" valueReference="1140307" description="Operating state a1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[14].x_op[8]" valueReference="1140308" description="Operating state a2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[14].K[1,1]" valueReference="1141101" description="Gain of the biceps on θ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[14].K[1,2]" valueReference="1141102" description="Gain of the biceps on θ̇ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[14].K[1,3]" valueReference="1141103" description="Gain of the biceps on Ft1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[14].K[1,4]" valueReference="1141104" description="Gain of the biceps on Ft2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[14].K[1,5]" valueReference="1141105" description="Gain of the biceps on l̇m1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[14].K[1,6]" valueReference="1141106" description="Gain of the biceps on l̇m2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[14].K[1,7]" valueReference="1141107" description="Gain of the biceps on a1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[14].K[1,8]" valueReference="1141108" description="Gain of the biceps on a2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[14].K[2,1]" valueReference="1141201" description="Gain of the triceps on θ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[14].K[2,2]" valueReference="1141202" description="Gain of the triceps on θ̇ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[14].K[2,3]" valueReference="1141203" description="Gain of the triceps on Ft1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[14].K[2,4]" valueReference="1141204" description="Gain of the triceps on Ft2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[14].K[2,5]" valueReference="1141205" description="Gain of the triceps on l̇m1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[14].K[2,6]" valueReference="1141206" description="Gain of the triceps on l̇m2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[14].K[2,7]" valueReference="1141207" description="Gain of the triceps on a1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[14].K[2,8]" valueReference="1141208" description="Gain of the triceps on a2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[15].angle" valueReference="1150000" description="Angle of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[15].u_op[1]" valueReference="1150101" description="Holding excitation of the biceps of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[15].u_op[2]" valueReference="1150102" description="Holding excitation of the triceps of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[15].K_integral[1]" valueReference="1150201" description="LQI gain Kξ of the biceps of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[15].K_integral[2]" valueReference="1150202" description="LQI gain Kξ of the triceps of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[15].x_op[1]" valueReference="1150301" description="Operating state θ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[15].x_op[2]" valueReference="1150302" description="Operating state θ̇ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[15].x_op[3]" valueReference="1150303" description="Operating state Ft1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[15].x_op[4]" valueReference="1150304" description="Operating state Ft2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[15].x_op[5]" valueReference="1150305" description="Operating state l̇m1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[15].x_op[6]" valueReference="1150306" description="Operating state l̇m2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[15].x_op[7]" valueReference="1150307" description="Operating state a1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[15].x_op[8]" valueReference="1150308" description="Operating state a2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[15].K[1,1]" valueReference="1151101" description="Gain of the biceps on θ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[15].K[1,2]" valueReference="1151102" description="Gain of the biceps on θ̇ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[15].K[1,3]" valueReference="1151103" description="Gain of the biceps on Ft1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[15].K[1,4]" valueReference="1151104" description="Gain of the biceps on Ft2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[15].K[1,5]" valueReference="1151105" description="Gain of the biceps on l̇m1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[15].K[1,6]" valueReference="1151106" description="Gain of the biceps on l̇m2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[15].K[1,7]" valueReference="1151107" description="Gain of the biceps on a1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[15].K[1,8]" valueReference="1151108" description="Gain of the biceps on a2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[15].K[2,1]" valueReference="1151201" description="Gain of the triceps on θ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[15].K[2,2]" valueReference="1151202" description="Gain of the triceps on θ̇ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[15].K[2,3]" valueReference="1151203" description="Gain of the triceps on Ft1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[15].K[2,4]" valueReference="1151204" description="Gain of the triceps on Ft2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[15].K[2,5]" valueReference="1151205" description="Gain of the triceps on l̇m1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[15].K[2,6]" valueReference="1151206" description="Gain of the triceps on l̇m2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[15].K[2,7]" valueReference="1151207" description="Gain of the triceps on a1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[15].K[2,8]" valueReference="1151208" description="Gain of the triceps on a2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[16].angle" valueReference="1160000" description="Angle of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[16].u_op[1]" valueReference="1160101" description="Holding excitation of the biceps of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[16].u_op[2]" valueReference="1160102" description="Holding excitation of the triceps of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[16].K_integral[1]" valueReference="1160201" description="LQI gain Kξ of the biceps of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[16].K_integral[2]" valueReference="1160202" description="LQI gain Kξ of the triceps of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[16].x_op[1]" valueReference="1160301" description="Operating state θ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[16].x_op[2]" valueReference="1160302" description="Operating state θ̇ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[16].x_op[3]" valueReference="1160303" description="Operating state Ft1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[16].x_op[4]" valueReference="1160304" description="Operating state Ft2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[16].x_op[5]" valueReference="1160305" description="Operating state l̇m1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[16].x_op[6]" valueReference="1160306" description="Operating state l̇m2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[16].x_op[7]" valueReference="1160307" description="Operating state a1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[16].x_op[8]" valueReference="1160308" description="Operating state a2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[16].K[1,1]" valueReference="1161101" description="Gain of the biceps on θ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[16].K[1,2]" valueReference="1161102" description="Gain of the biceps on θ̇ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[16].K[1,3]" valueReference="1161103" description="Gain of the biceps on Ft1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[16].K[1,4]" valueReference="1161104" description="Gain of the biceps on Ft2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[16].K[1,5]" valueReference="1161105" description="Gain of the biceps on l̇m1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[16].K[1,6]" valueReference="1161106" description="Gain of the biceps on l̇m2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[16].K[1,7]" valueReference="1161107" description="Gain of the biceps on a1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[16].K[1,8]" valueReference="1161108" description="Gain of the biceps on a2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[16].K[2,1]" valueReference="1161201" description="Gain of the triceps on θ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[16].K[2,2]" valueReference="1161202" description="Gain of the triceps on θ̇ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[16].K[2,3]" valueReference="1161203" description="Gain of the triceps on Ft1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[16].K[2,4]" valueReference="1161204" description="Gain of the triceps on Ft2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[16].K[2,5]" valueReference="1161205" description="Gain of the triceps on l̇m1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[16].K[2,6]" valueReference="1161206" description="Gain of the triceps on l̇m2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[16].K[2,7]" valueReference="1161207" description="Gain of the triceps on a1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[16].K[2,8]" valueReference="1161208" description="Gain of the triceps on a2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[17].angle" valueReference="1170000" description="Angle of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[17].u_op[1]" valueReference="1170101" description="Holding excitation of the biceps of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[17].u_op[2]" valueReference="1170102" description="Holding excitation of the triceps of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[17].K_integral[1]" valueReference="1170201" description="LQI gain Kξ of the biceps of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[17].K_integral[2]" valueReference="1170202" description="LQI gain Kξ of the triceps of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[17].x_op[1]" valueReference="1170301" description="Operating state θ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[17].x_op[2]" valueReference="1170302" description="Operating state θ̇ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[17].x_op[3]" valueReference="1170303" description="Operating state Ft1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[17].x_op[4]" valueReference="1170304" description="Operating state Ft2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[17].x_op[5]" valueReference="1170305" description="Operating state l̇m1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[17].x_op[6]" valueReference="1170306" description="Operating state l̇m2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[17].x_op[7]" valueReference="1170307" description="Operating state a1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[17].x_op[8]" valueReference="1170308" description="Operating state a2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[17].K[1,1]" valueReference="1171101" description="Gain of the biceps on θ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[17].K[1,2]" valueReference="1171102" description="Gain of the biceps on θ̇ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[17].K[1,3]" valueReference="1171103" description="Gain of the biceps on Ft1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[17].K[1,4]" valueReference="1171104" description="Gain of the biceps on Ft2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[17].K[1,5]" valueReference="1171105" description="Gain of the biceps on l̇m1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[17].K[1,6]" valueReference="1171106" description="Gain of the biceps on l̇m2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[17].K[1,7]" valueReference="1171107" description="Gain of the biceps on a1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[17].K[1,8]" valueReference="1171108" description="Gain of the biceps on a2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[17].K[2,1]" valueReference="1171201" description="Gain of the triceps on θ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[17].K[2,2]" valueReference="1171202" description="Gain of the triceps on θ̇ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[17].K[2,3]" valueReference="1171203" description="Gain of the triceps on Ft1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[17].K[2,4]" valueReference="1171204" description="Gain of the triceps on Ft2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[17].K[2,5]" valueReference="1171205" description="Gain of the triceps on l̇m1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[17].K[2,6]" valueReference="1171206" description="Gain of the triceps on l̇m2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[17].K[2,7]" valueReference="1171207" description="Gain of the triceps on a1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[17].K[2,8]" valueReference="1171208" description="Gain of the triceps on a2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[18].angle" valueReference="1180000" description="Angle of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[18].u_op[1]" valueReference="1180101" description="Holding excitation of the biceps of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[18].u_op[2]" valueReference="1180102" description="Holding excitation of the triceps of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[18].K_integral[1]" valueReference="1180201" description="LQI gain Kξ of the biceps of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[18].K_integral[2]" valueReference="1180202" description="LQI gain Kξ of the triceps of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[18].x_op[1]" valueReference="1180301" description="Operating state θ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[18].x_op[2]" valueReference="1180302" description="Operating state θ̇ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[18].x_op[3]" valueReference="1180303" description="Operating state Ft1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[18].x_op[4]" valueReference="1180304" description="Operating state Ft2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[18].x_op[5]" valueReference="1180305" description="Operating state l̇m1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[18].x_op[6]" valueReference="1180306" description="Operating state l̇m2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[18].x_op[7]" valueReference="1180307" description="Operating state a1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[18].x_op[8]" valueReference="1180308" description="Operating state a2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[18].K[1,1]" valueReference="1181101" description="Gain of the biceps on θ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[18].K[1,2]" valueReference="1181102" description="Gain of the biceps on θ̇ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[18].K[1,3]" valueReference="1181103" description="Gain of the biceps on Ft1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[18].K[1,4]" valueReference="1181104" description="Gain of the biceps on Ft2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[18].K[1,5]" valueReference="1181105" description="Gain of the biceps on l̇m1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[18].K[1,6]" valueReference="1181106" description="Gain of the biceps on l̇m2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[18].K[1,7]" valueReference="1181107" description="Gain of the biceps on a1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[18].K[1,8]" valueReference="1181108" description="Gain of the biceps on a2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[18].K[2,1]" valueReference="1181201" description="Gain of the triceps on θ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[18].K[2,2]" valueReference="1181202" description="Gain of the triceps on θ̇ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[18].K[2,3]" valueReference="1181203" description="Gain of the triceps on Ft1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[18].K[2,4]" valueReference="1181204" description="Gain of the triceps on Ft2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[18].K[2,5]" valueReference="1181205" description="Gain of the triceps on l̇m1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[18].K[2,6]" valueReference="1181206" description="Gain of the triceps on l̇m2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[18].K[2,7]" valueReference="1181207" description="Gain of the triceps on a1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[18].K[2,8]" valueReference="1181208" description="Gain of the triceps on a2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[19].angle" valueReference="1190000" description="Angle of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[19].u_op[1]" valueReference="1190101" description="Holding excitation of the biceps of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[19].u_op[2]" valueReference="1190102" description="Holding excitation of the triceps of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[19].K_integral[1]" valueReference="1190201" description="LQI gain Kξ of the biceps of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[19].K_integral[2]" valueReference="1190202" description="LQI gain Kξ of the triceps of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[19].x_op[1]" valueReference="1190301" description="Operating state θ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[19].x_op[2]" valueReference="1190302" description="Operating state θ̇ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[19].x_op[3]" valueReference="1190303" description="Operating state Ft1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[19].x_op[4]" valueReference="1190304" description="Operating state Ft2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[19].x_op[5]" valueReference="1190305" description="Operating state l̇m1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[19].x_op[6]" valueReference="1190306" description="Operating state l̇m2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[19].x_op[7]" valueReference="1190307" description="Operating state a1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[19].x_op[8]" valueReference="1190308" description="Operating state a2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[19].K[1,1]" valueReference="1191101" description="Gain of the biceps on θ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[19].K[1,2]" valueReference="1191102" description="Gain of the biceps on θ̇ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[19].K[1,3]" valueReference="1191103" description="Gain of the biceps on Ft1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[19].K[1,4]" valueReference="1191104" description="Gain of the biceps on Ft2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[19].K[1,5]" valueReference="1191105" description="Gain of the biceps on l̇m1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[19].K[1,6]" valueReference="1191106" description="Gain of the biceps on l̇m2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[19].K[1,7]" valueReference="1191107" description="Gain of the biceps on a1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[19].K[1,8]" valueReference="1191108" description="Gain of the biceps on a2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[19].K[2,1]" valueReference="1191201" description="Gain of the triceps on θ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[19].K[2,2]" valueReference="1191202" description="Gain of the triceps on θ̇ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[19].K[2,3]" valueReference="1191203" description="Gain of the triceps on Ft1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[19].K[2,4]" valueReference="1191204" description="Gain of the triceps on Ft2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[19].K[2,5]" valueReference="1191205" description="Gain of the triceps on l̇m1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[19].K[2,6]" valueReference="1191206" description="Gain of the triceps on l̇m2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[19].K[2,7]" valueReference="1191207" description="Gain of the triceps on a1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[19].K[2,8]" valueReference="1191208" description="Gain of the triceps on a2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[20].angle" valueReference="1200000" description="Angle of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[20].u_op[1]" valueReference="1200101" description="Holding excitation of the biceps of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[20].u_op[2]" valueReference="1200102" description="Holding excitation of the triceps of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[20].K_integral[1]" valueReference="1200201" description="LQI gain Kξ of the biceps of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[20].K_integral[2]" valueReference="1200202" description="LQI gain Kξ of the triceps of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[20].x_op[1]" valueReference="1200301" description="Operating state θ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[20].x_op[2]" valueReference="1200302" description="Operating state θ̇ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[20].x_op[3]" valueReference="1200303" description="Operating state Ft1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[20].x_op[4]" valueReference="1200304" description="Operating state Ft2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[20].x_op[5]" valueReference="1200305" description="Operating state l̇m1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[20].x_op[6]" valueReference="1200306" description="Operating state l̇m2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[20].x_op[7]" valueReference="1200307" description="Operating state a1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[20].x_op[8]" valueReference="1200308" description="Operating state a2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[20].K[1,1]" valueReference="1201101" description="Gain of the biceps on θ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[20].K[1,2]" valueReference="1201102" description="Gain of the biceps on θ̇ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[20].K[1,3]" valueReference="1201103" description="Gain of the biceps on Ft1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[20].K[1,4]" valueReference="1201104" description="Gain of the biceps on Ft2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[20].K[1,5]" valueReference="1201105" description="Gain of the biceps on l̇m1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[20].K[1,6]" valueReference="1201106" description="Gain of the biceps on l̇m2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[20].K[1,7]" valueReference="1201107" description="Gain of the biceps on a1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[20].K[1,8]" valueReference="1201108" description="Gain of the biceps on a2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[20].K[2,1]" valueReference="1201201" description="Gain of the triceps on θ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[20].K[2,2]" valueReference="1201202" description="Gain of the triceps on θ̇ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[20].K[2,3]" valueReference="1201203" description="Gain of the triceps on Ft1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[20].K[2,4]" valueReference="1201204" description="Gain of the triceps on Ft2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[20].K[2,5]" valueReference="1201205" description="Gain of the triceps on l̇m1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[20].K[2,6]" valueReference="1201206" description="Gain of the triceps on l̇m2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[20].K[2,7]" valueReference="1201207" description="Gain of the triceps on a1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[20].K[2,8]" valueReference="1201208" description="Gain of the triceps on a2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[21].angle" valueReference="1210000" description="Angle of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[21].u_op[1]" valueReference="1210101" description="Holding excitation of the biceps of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[21].u_op[2]" valueReference="1210102" description="Holding excitation of the triceps of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[21].K_integral[1]" valueReference="1210201" description="LQI gain Kξ of the biceps of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[21].K_integral[2]" valueReference="1210202" description="LQI gain Kξ of the triceps of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[21].x_op[1]" valueReference="1210301" description="Operating state θ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[21].x_op[2]" valueReference="1210302" description="Operating state θ̇ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[21].x_op[3]" valueReference="1210303" description="Operating state Ft1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[21].x_op[4]" valueReference="1210304" description="Operating state Ft2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[21].x_op[5]" valueReference="1210305" description="Operating state l̇m1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[21].x_op[6]" valueReference="1210306" description="Operating state l̇m2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[21].x_op[7]" valueReference="1210307" description="Operating state a1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[21].x_op[8]" valueReference="1210308" description="Operating state a2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[21].K[1,1]" valueReference="1211101" description="Gain of the biceps on θ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[21].K[1,2]" valueReference="1211102" description="Gain of the biceps on θ̇ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[21].K[1,3]" valueReference="1211103" description="Gain of the biceps on Ft1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[21].K[1,4]" valueReference="1211104" description="Gain of the biceps on Ft2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[21].K[1,5]" valueReference="1211105" description="Gain of the biceps on l̇m1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[21].K[1,6]" valueReference="1211106" description="Gain of the biceps on l̇m2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[21].K[1,7]" valueReference="1211107" description="Gain of the biceps on a1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[21].K[1,8]" valueReference="1211108" description="Gain of the biceps on a2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[21].K[2,1]" valueReference="1211201" description="Gain of the triceps on θ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[21].K[2,2]" valueReference="1211202" description="Gain of the triceps on θ̇ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[21].K[2,3]" valueReference="1211203" description="Gain of the triceps on Ft1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[21].K[2,4]" valueReference="1211204" description="Gain of the triceps on Ft2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[21].K[2,5]" valueReference="1211205" description="Gain of the triceps on l̇m1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[21].K[2,6]" valueReference="1211206" description="Gain of the triceps on l̇m2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[21].K[2,7]" valueReference="1211207" description="Gain of the triceps on a1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[21].K[2,8]" valueReference="1211208" description="Gain of the triceps on a2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[22].angle" valueReference="1220000" description="Angle of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[22].u_op[1]" valueReference="1220101" description="Holding excitation of the biceps of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[22].u_op[2]" valueReference="1220102" description="Holding excitation of the triceps of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[22].K_integral[1]" valueReference="1220201" description="LQI gain Kξ of the biceps of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[22].K_integral[2]" valueReference="1220202" description="LQI gain Kξ of the triceps of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[22].x_op[1]" valueReference="1220301" description="Operating state θ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[22].x_op[2]" valueReference="1220302" description="Operating state θ̇ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[22].x_op[3]" valueReference="1220303" description="Operating state Ft1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[22].x_op[4]" valueReference="1220304" description="Operating state Ft2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[22].x_op[5]" valueReference="1220305" description="Operating state l̇m1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[22].x_op[6]" valueReference="1220306" description="Operating state l̇m2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[22].x_op[7]" valueReference="1220307" description="Operating state a1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[22].x_op[8]" valueReference="1220308" description="Operating state a2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[22].K[1,1]" valueReference="1221101" description="Gain of the biceps on θ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[22].K[1,2]" valueReference="1221102" description="Gain of the biceps on θ̇ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[22].K[1,3]" valueReference="1221103" description="Gain of the biceps on Ft1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[22].K[1,4]" valueReference="1221104" description="Gain of the biceps on Ft2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[22].K[1,5]" valueReference="1221105" description="Gain of the biceps on l̇m1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[22].K[1,6]" valueReference="1221106" description="Gain of the biceps on l̇m2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[22].K[1,7]" valueReference="1221107" description="Gain of the biceps on a1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[22].K[1,8]" valueReference="1221108" description="Gain of the biceps on a2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[22].K[2,1]" valueReference="1221201" description="Gain of the triceps on θ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[22].K[2,2]" valueReference="1221202" description="Gain of the triceps on θ̇ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[22].K[2,3]" valueReference="1221203" description="Gain of the triceps on Ft1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[22].K[2,4]" valueReference="1221204" description="Gain of the triceps on Ft2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[22].K[2,5]" valueReference="1221205" description="Gain of the triceps on l̇m1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[22].K[2,6]" valueReference="1221206" description="Gain of the triceps on l̇m2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[22].K[2,7]" valueReference="1221207" description="Gain of the triceps on a1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[22].K[2,8]" valueReference="1221208" description="Gain of the triceps on a2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[23].angle" valueReference="1230000" description="Angle of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[23].u_op[1]" valueReference="1230101" description="Holding excitation of the biceps of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[23].u_op[2]" valueReference="1230102" description="Holding excitation of the triceps of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[23].K_integral[1]" valueReference="1230201" description="LQI gain Kξ of the biceps of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[23].K_integral[2]" valueReference="1230202" description="LQI gain Kξ of the triceps of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[23].x_op[1]" valueReference="1230301" description="Operating state θ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[23].x_op[2]" valueReference="1230302" description="Operating state θ̇ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[23].x_op[3]" valueReference="1230303" description="Operating state Ft1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[23].x_op[4]" valueReference="1230304" description="Operating state Ft2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[23].x_op[5]" valueReference="1230305" description="Operating state l̇m1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[23].x_op[6]" valueReference="1230306" description="Operating state l̇m2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[23].x_op[7]" valueReference="1230307" description="Operating state a1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[23].x_op[8]" valueReference="1230308" description="Operating state a2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[23].K[1,1]" valueReference="1231101" description="Gain of the biceps on θ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[23].K[1,2]" valueReference="1231102" description="Gain of the biceps on θ̇ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[23].K[1,3]" valueReference="1231103" description="Gain of the biceps on Ft1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[23].K[1,4]" valueReference="1231104" description="Gain of the biceps on Ft2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[23].K[1,5]" valueReference="1231105" description="Gain of the biceps on l̇m1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[23].K[1,6]" valueReference="1231106" description="Gain of the biceps on l̇m2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[23].K[1,7]" valueReference="1231107" description="Gain of the biceps on a1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[23].K[1,8]" valueReference="1231108" description="Gain of the biceps on a2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[23].K[2,1]" valueReference="1231201" description="Gain of the triceps on θ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[23].K[2,2]" valueReference="1231202" description="Gain of the triceps on θ̇ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[23].K[2,3]" valueReference="1231203" description="Gain of the triceps on Ft1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[23].K[2,4]" valueReference="1231204" description="Gain of the triceps on Ft2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[23].K[2,5]" valueReference="1231205" description="Gain of the triceps on l̇m1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[23].K[2,6]" valueReference="1231206" description="Gain of the triceps on l̇m2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[23].K[2,7]" valueReference="1231207" description="Gain of the triceps on a1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[23].K[2,8]" valueReference="1231208" description="Gain of the triceps on a2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[24].angle" valueReference="1240000" description="Angle of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[24].u_op[1]" valueReference="1240101" description="Holding excitation of the biceps of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[24].u_op[2]" valueReference="1240102" description="Holding excitation of the triceps of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[24].K_integral[1]" valueReference="1240201" description="LQI gain Kξ of the biceps of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[24].K_integral[2]" valueReference="1240202" description="LQI gain Kξ of the triceps of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[24].x_op[1]" valueReference="1240301" description="Operating state θ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[24].x_op[2]" valueReference="1240302" description="Operating state θ̇ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[24].x_op[3]" valueReference="1240303" description="Operating state Ft1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[24].x_op[4]" valueReference="1240304" description="Operating state Ft2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[24].x_op[5]" valueReference="1240305" description="Operating state l̇m1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[24].x_op[6]" valueReference="1240306" description="Operating state l̇m2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[24].x_op[7]" valueReference="1240307" description="Operating state a1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[24].x_op[8]" valueReference="1240308" description="Operating state a2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[24].K[1,1]" valueReference="1241101" description="Gain of the biceps on θ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[24].K[1,2]" valueReference="1241102" description="Gain of the biceps on θ̇ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[24].K[1,3]" valueReference="1241103" description="Gain of the biceps on Ft1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[24].K[1,4]" valueReference="1241104" description="Gain of the biceps on Ft2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[24].K[1,5]" valueReference="1241105" description="Gain of the biceps on l̇m1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[24].K[1,6]" valueReference="1241106" description="Gain of the biceps on l̇m2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[24].K[1,7]" valueReference="1241107" description="Gain of the biceps on a1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[24].K[1,8]" valueReference="1241108" description="Gain of the biceps on a2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[24].K[2,1]" valueReference="1241201" description="Gain of the triceps on θ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[24].K[2,2]" valueReference="1241202" description="Gain of the triceps on θ̇ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[24].K[2,3]" valueReference="1241203" description="Gain of the triceps on Ft1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[24].K[2,4]" valueReference="1241204" description="Gain of the triceps on Ft2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[24].K[2,5]" valueReference="1241205" description="Gain of the triceps on l̇m1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[24].K[2,6]" valueReference="1241206" description="Gain of the triceps on l̇m2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[24].K[2,7]" valueReference="1241207" description="Gain of the triceps on a1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[24].K[2,8]" valueReference="1241208" description="Gain of the triceps on a2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[25].angle" valueReference="1250000" description="Angle of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[25].u_op[1]" valueReference="1250101" description="Holding excitation of the biceps of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[25].u_op[2]" valueReference="1250102" description="Holding excitation of the triceps of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[25].K_integral[1]" valueReference="1250201" description="LQI gain Kξ of the biceps of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[25].K_integral[2]" valueReference="1250202" description="LQI gain Kξ of the triceps of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[25].x_op[1]" valueReference="1250301" description="Operating state θ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[25].x_op[2]" valueReference="1250302" description="Operating state θ̇ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[25].x_op[3]" valueReference="1250303" description="Operating state Ft1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[25].x_op[4]" valueReference="1250304" description="Operating state Ft2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[25].x_op[5]" valueReference="1250305" description="Operating state l̇m1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[25].x_op[6]" valueReference="1250306" description="Operating state l̇m2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[25].x_op[7]" valueReference="1250307" description="Operating state a1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[25].x_op[8]" valueReference="1250308" description="Operating state a2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[25].K[1,1]" valueReference="1251101" description="Gain of the biceps on θ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[25].K[1,2]" valueReference="1251102" description="Gain of the biceps on θ̇ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[25].K[1,3]" valueReference="1251103" description="Gain of the biceps on Ft1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[25].K[1,4]" valueReference="1251104" description="Gain of the biceps on Ft2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[25].K[1,5]" valueReference="1251105" description="Gain of the biceps on l̇m1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[25].K[1,6]" valueReference="1251106" description="Gain of the biceps on l̇m2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[25].K[1,7]" valueReference="1251107" description="Gain of the biceps on a1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[25].K[1,8]" valueReference="1251108" description="Gain of the biceps on a2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[25].K[2,1]" valueReference="1251201" description="Gain of the triceps on θ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[25].K[2,2]" valueReference="1251202" description="Gain of the triceps on θ̇ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[25].K[2,3]" valueReference="1251203" description="Gain of the triceps on Ft1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[25].K[2,4]" valueReference="1251204" description="Gain of the triceps on Ft2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[25].K[2,5]" valueReference="1251205" description="Gain of the triceps on l̇m1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[25].K[2,6]" valueReference="1251206" description="Gain of the triceps on l̇m2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[25].K[2,7]" valueReference="1251207" description="Gain of the triceps on a1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[25].K[2,8]" valueReference="1251208" description="Gain of the triceps on a2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[26].angle" valueReference="1260000" description="Angle of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[26].u_op[1]" valueReference="1260101" description="Holding excitation of the biceps of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[26].u_op[2]" valueReference="1260102" description="Holding excitation of the triceps of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[26].K_integral[1]" valueReference="1260201" description="LQI gain Kξ of the biceps of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[26].K_integral[2]" valueReference="1260202" description="LQI gain Kξ of the triceps of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[26].x_op[1]" valueReference="1260301" description="Operating state θ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[26].x_op[2]" valueReference="1260302" description="Operating state θ̇ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[26].x_op[3]" valueReference="1260303" description="Operating state Ft1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[26].x_op[4]" valueReference="1260304" description="Operating state Ft2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[26].x_op[5]" valueReference="1260305" description="Operating state l̇m1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[26].x_op[6]" valueReference="1260306" description="Operating state l̇m2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[26].x_op[7]" valueReference="1260307" description="Operating state a1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[26].x_op[8]" valueReference="1260308" description="Operating state a2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[26].K[1,1]" valueReference="1261101" description="Gain of the biceps on θ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[26].K[1,2]" valueReference="1261102" description="Gain of the biceps on θ̇ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[26].K[1,3]" valueReference="1261103" description="Gain of the biceps on Ft1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[26].K[1,4]" valueReference="1261104" description="Gain of the biceps on Ft2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[26].K[1,5]" valueReference="1261105" description="Gain of the biceps on l̇m1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[26].K[1,6]" valueReference="1261106" description="Gain of the biceps on l̇m2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[26].K[1,7]" valueReference="1261107" description="Gain of the biceps on a1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[26].K[1,8]" valueReference="1261108" description="Gain of the biceps on a2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[26].K[2,1]" valueReference="1261201" description="Gain of the triceps on θ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[26].K[2,2]" valueReference="1261202" description="Gain of the triceps on θ̇ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[26].K[2,3]" valueReference="1261203" description="Gain of the triceps on Ft1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[26].K[2,4]" valueReference="1261204" description="Gain of the triceps on Ft2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[26].K[2,5]" valueReference="1261205" description="Gain of the triceps on l̇m1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[26].K[2,6]" valueReference="1261206" description="Gain of the triceps on l̇m2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[26].K[2,7]" valueReference="1261207" description="Gain of the triceps on a1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[26].K[2,8]" valueReference="1261208" description="Gain of the triceps on a2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[27].angle" valueReference="1270000" description="Angle of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[27].u_op[1]" valueReference="1270101" description="Holding excitation of the biceps of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[27].u_op[2]" valueReference="1270102" description="Holding excitation of the triceps of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[27].K_integral[1]" valueReference="1270201" description="LQI gain Kξ of the biceps of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[27].K_integral[2]" valueReference="1270202" description="LQI gain Kξ of the triceps of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[27].x_op[1]" valueReference="1270301" description="Operating state θ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[27].x_op[2]" valueReference="1270302" description="Operating state θ̇ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[27].x_op[3]" valueReference="1270303" description="Operating state Ft1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[27].x_op[4]" valueReference="1270304" description="Operating state Ft2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[27].x_op[5]" valueReference="1270305" description="Operating state l̇m1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[27].x_op[6]" valueReference="1270306" description="Operating state l̇m2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[27].x_op[7]" valueReference="1270307" description="Operating state a1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[27].x_op[8]" valueReference="1270308" description="Operating state a2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[27].K[1,1]" valueReference="1271101" description="Gain of the biceps on θ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[27].K[1,2]" valueReference="1271102" description="Gain of the biceps on θ̇ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[27].K[1,3]" valueReference="1271103" description="Gain of the biceps on Ft1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[27].K[1,4]" valueReference="1271104" description="Gain of the biceps on Ft2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[27].K[1,5]" valueReference="1271105" description="Gain of the biceps on l̇m1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[27].K[1,6]" valueReference="1271106" description="Gain of the biceps on l̇m2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[27].K[1,7]" valueReference="1271107" description="Gain of the biceps on a1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[27].K[1,8]" valueReference="1271108" description="Gain of the biceps on a2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[27].K[2,1]" valueReference="1271201" description="Gain of the triceps on θ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[27].K[2,2]" valueReference="1271202" description="Gain of the triceps on θ̇ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[27].K[2,3]" valueReference="1271203" description="Gain of the triceps on Ft1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[27].K[2,4]" valueReference="1271204" description="Gain of the triceps on Ft2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[27].K[2,5]" valueReference="1271205" description="Gain of the triceps on l̇m1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[27].K[2,6]" valueReference="1271206" description="Gain of the triceps on l̇m2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[27].K[2,7]" valueReference="1271207" description="Gain of the triceps on a1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[27].K[2,8]" valueReference="1271208" description="Gain of the triceps on a2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[28].angle" valueReference="1280000" description="Angle of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[28].u_op[1]" valueReference="1280101" description="Holding excitation of the biceps of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[28].u_op[2]" valueReference="1280102" description="Holding excitation of the triceps of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[28].K_integral[1]" valueReference="1280201" description="LQI gain Kξ of the biceps of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[28].K_integral[2]" valueReference="1280202" description="LQI gain Kξ of the triceps of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[28].x_op[1]" valueReference="1280301" description="Operating state θ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[28].x_op[2]" valueReference="1280302" description="Operating state θ̇ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[28].x_op[3]" valueReference="1280303" description="Operating state Ft1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[28].x_op[4]" valueReference="1280304" description="Operating state Ft2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[28].x_op[5]" valueReference="1280305" description="Operating state l̇m1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[28].x_op[6]" valueReference="1280306" description="Operating state l̇m2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[28].x_op[7]" valueReference="1280307" description="Operating state a1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[28].x_op[8]" valueReference="1280308" description="Operating state a2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[28].K[1,1]" valueReference="1281101" description="Gain of the biceps on θ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[28].K[1,2]" valueReference="1281102" description="Gain of the biceps on θ̇ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[28].K[1,3]" valueReference="1281103" description="Gain of the biceps on Ft1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[28].K[1,4]" valueReference="1281104" description="Gain of the biceps on Ft2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[28].K[1,5]" valueReference="1281105" description="Gain of the biceps on l̇m1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[28].K[1,6]" valueReference="1281106" description="Gain of the biceps on l̇m2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[28].K[1,7]" valueReference="1281107" description="Gain of the biceps on a1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[28].K[1,8]" valueReference="1281108" description="Gain of the biceps on a2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[28].K[2,1]" valueReference="1281201" description="Gain of the triceps on θ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[28].K[2,2]" valueReference="1281202" description="Gain of the triceps on θ̇ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[28].K[2,3]" valueReference="1281203" description="Gain of the triceps on Ft1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[28].K[2,4]" valueReference="1281204" description="Gain of the triceps on Ft2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[28].K[2,5]" valueReference="1281205" description="Gain of the triceps on l̇m1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[28].K[2,6]" valueReference="1281206" description="Gain of the triceps on l̇m2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[28].K[2,7]" valueReference="1281207" description="Gain of the triceps on a1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[28].K[2,8]" valueReference="1281208" description="Gain of the triceps on a2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[29].angle" valueReference="1290000" description="Angle of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[29].u_op[1]" valueReference="1290101" description="Holding excitation of the biceps of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[29].u_op[2]" valueReference="1290102" description="Holding excitation of the triceps of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[29].K_integral[1]" valueReference="1290201" description="LQI gain Kξ of the biceps of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[29].K_integral[2]" valueReference="1290202" description="LQI gain Kξ of the triceps of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[29].x_op[1]" valueReference="1290301" description="Operating state θ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[29].x_op[2]" valueReference="1290302" description="Operating state θ̇ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[29].x_op[3]" valueReference="1290303" description="Operating state Ft1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[29].x_op[4]" valueReference="1290304" description="Operating state Ft2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[29].x_op[5]" valueReference="1290305" description="Operating state l̇m1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[29].x_op[6]" valueReference="1290306" description="Operating state l̇m2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[29].x_op[7]" valueReference="1290307" description="Operating state a1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[29].x_op[8]" valueReference="1290308" description="Operating state a2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[29].K[1,1]" valueReference="1291101" description="Gain of the biceps on θ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[29].K[1,2]" valueReference="1291102" description="Gain of the biceps on θ̇ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[29].K[1,3]" valueReference="1291103" description="Gain of the biceps on Ft1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[29].K[1,4]" valueReference="1291104" description="Gain of the biceps on Ft2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[29].K[1,5]" valueReference="1291105" description="Gain of the biceps on l̇m1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[29].K[1,6]" valueReference="1291106" description="Gain of the biceps on l̇m2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[29].K[1,7]" valueReference="1291107" description="Gain of the biceps on a1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[29].K[1,8]" valueReference="1291108" description="Gain of the biceps on a2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[29].K[2,1]" valueReference="1291201" description="Gain of the triceps on θ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[29].K[2,2]" valueReference="1291202" description="Gain of the triceps on θ̇ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[29].K[2,3]" valueReference="1291203" description="Gain of the triceps on Ft1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[29].K[2,4]" valueReference="1291204" description="Gain of the triceps on Ft2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[29].K[2,5]" valueReference="1291205" description="Gain of the triceps on l̇m1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[29].K[2,6]" valueReference="1291206" description="Gain of the triceps on l̇m2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[29].K[2,7]" valueReference="1291207" description="Gain of the triceps on a1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[29].K[2,8]" valueReference="1291208" description="Gain of the triceps on a2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[30].angle" valueReference="1300000" description="Angle of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[30].u_op[1]" valueReference="1300101" description="Holding excitation of the biceps of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[30].u_op[2]" valueReference="1300102" description="Holding excitation of the triceps of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[30].K_integral[1]" valueReference="1300201" description="LQI gain Kξ of the biceps of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[30].K_integral[2]" valueReference="1300202" description="LQI gain Kξ of the triceps of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[30].x_op[1]" valueReference="1300301" description="Operating state θ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[30].x_op[2]" valueReference="1300302" description="Operating state θ̇ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[30].x_op[3]" valueReference="1300303" description="Operating state Ft1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[30].x_op[4]" valueReference="1300304" description="Operating state Ft2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[30].x_op[5]" valueReference="1300305" description="Operating state l̇m1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[30].x_op[6]" valueReference="1300306" description="Operating state l̇m2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[30].x_op[7]" valueReference="1300307" description="Operating state a1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[30].x_op[8]" valueReference="1300308" description="Operating state a2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[30].K[1,1]" valueReference="1301101" description="Gain of the biceps on θ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[30].K[1,2]" valueReference="1301102" description="Gain of the biceps on θ̇ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[30].K[1,3]" valueReference="1301103" description="Gain of the biceps on Ft1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[30].K[1,4]" valueReference="1301104" description="Gain of the biceps on Ft2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[30].K[1,5]" valueReference="1301105" description="Gain of the biceps on l̇m1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[30].K[1,6]" valueReference="1301106" description="Gain of the biceps on l̇m2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[30].K[1,7]" valueReference="1301107" description="Gain of the biceps on a1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[30].K[1,8]" valueReference="1301108" description="Gain of the biceps on a2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[30].K[2,1]" valueReference="1301201" description="Gain of the triceps on θ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[30].K[2,2]" valueReference="1301202" description="Gain of the triceps on θ̇ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[30].K[2,3]" valueReference="1301203" description="Gain of the triceps on Ft1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[30].K[2,4]" valueReference="1301204" description="Gain of the triceps on Ft2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[30].K[2,5]" valueReference="1301205" description="Gain of the triceps on l̇m1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[30].K[2,6]" valueReference="1301206" description="Gain of the triceps on l̇m2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[30].K[2,7]" valueReference="1301207" description="Gain of the triceps on a1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[30].K[2,8]" valueReference="1301208" description="Gain of the triceps on a2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[31].angle" valueReference="1310000" description="Angle of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[31].u_op[1]" valueReference="1310101" description="Holding excitation of the biceps of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[31].u_op[2]" valueReference="1310102" description="Holding excitation of the triceps of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[31].K_integral[1]" valueReference="1310201" description="LQI gain Kξ of the biceps of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[31].K_integral[2]" valueReference="1310202" description="LQI gain Kξ of the triceps of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[31].x_op[1]" valueReference="1310301" description="Operating state θ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[31].x_op[2]" valueReference="1310302" description="Operating state θ̇ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[31].x_op[3]" valueReference="1310303" description="Operating state Ft1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[31].x_op[4]" valueReference="1310304" description="Operating state Ft2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[31].x_op[5]" valueReference="1310305" description="Operating state l̇m1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[31].x_op[6]" valueReference="1310306" description="Operating state l̇m2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[31].x_op[7]" valueReference="1310307" description="Operating state a1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[31].x_op[8]" valueReference="1310308" description="Operating state a2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[31].K[1,1]" valueReference="1311101" description="Gain of the biceps on θ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[31].K[1,2]" valueReference="1311102" description="Gain of the biceps on θ̇ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[31].K[1,3]" valueReference="1311103" description="Gain of the biceps on Ft1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[31].K[1,4]" valueReference="1311104" description="Gain of the biceps on Ft2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[31].K[1,5]" valueReference="1311105" description="Gain of the biceps on l̇m1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[31].K[1,6]" valueReference="1311106" description="Gain of the biceps on l̇m2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[31].K[1,7]" valueReference="1311107" description="Gain of the biceps on a1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[31].K[1,8]" valueReference="1311108" description="Gain of the biceps on a2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[31].K[2,1]" valueReference="1311201" description="Gain of the triceps on θ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[31].K[2,2]" valueReference="1311202" description="Gain of the triceps on θ̇ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[31].K[2,3]" valueReference="1311203" description="Gain of the triceps on Ft1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[31].K[2,4]" valueReference="1311204" description="Gain of the triceps on Ft2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[31].K[2,5]" valueReference="1311205" description="Gain of the triceps on l̇m1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[31].K[2,6]" valueReference="1311206" description="Gain of the triceps on l̇m2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[31].K[2,7]" valueReference="1311207" description="Gain of the triceps on a1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[31].K[2,8]" valueReference="1311208" description="Gain of the triceps on a2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[32].angle" valueReference="1320000" description="Angle of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[32].u_op[1]" valueReference="1320101" description="Holding excitation of the biceps of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[32].u_op[2]" valueReference="1320102" description="Holding excitation of the triceps of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[32].K_integral[1]" valueReference="1320201" description="LQI gain Kξ of the biceps of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[32].K_integral[2]" valueReference="1320202" description="LQI gain Kξ of the triceps of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[32].x_op[1]" valueReference="1320301" description="Operating state θ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[32].x_op[2]" valueReference="1320302" description="Operating state θ̇ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[32].x_op[3]" valueReference="1320303" description="Operating state Ft1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[32].x_op[4]" valueReference="1320304" description="Operating state Ft2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[32].x_op[5]" valueReference="1320305" description="Operating state l̇m1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[32].x_op[6]" valueReference="1320306" description="Operating state l̇m2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[32].x_op[7]" valueReference="1320307" description="Operating state a1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[32].x_op[8]" valueReference="1320308" description="Operating state a2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[32].K[1,1]" valueReference="1321101" description="Gain of the biceps on θ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[32].K[1,2]" valueReference="1321102" description="Gain of the biceps on θ̇ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[32].K[1,3]" valueReference="1321103" description="Gain of the biceps on Ft1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[32].K[1,4]" valueReference="1321104" description="Gain of the biceps on Ft2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[32].K[1,5]" valueReference="1321105" description="Gain of the biceps on l̇m1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[32].K[1,6]" valueReference="1321106" description="Gain of the biceps on l̇m2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[32].K[1,7]" valueReference="1321107" description="Gain of the biceps on a1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[32].K[1,8]" valueReference="1321108" description="Gain of the biceps on a2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[32].K[2,1]" valueReference="1321201" description="Gain of the triceps on θ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[32].K[2,2]" valueReference="1321202" description="Gain of the triceps on θ̇ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[32].K[2,3]" valueReference="1321203" description="Gain of the triceps on Ft1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[32].K[2,4]" valueReference="1321204" description="Gain of the triceps on Ft2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[32].K[2,5]" valueReference="1321205" description="Gain of the triceps on l̇m1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[32].K[2,6]" valueReference="1321206" description="Gain of the triceps on l̇m2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[32].K[2,7]" valueReference="1321207" description="Gain of the triceps on a1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[32].K[2,8]" valueReference="1321208" description="Gain of the triceps on a2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[33].angle" valueReference="1330000" description="Angle of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[33].u_op[1]" valueReference="1330101" description="Holding excitation of the biceps of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[33].u_op[2]" valueReference="1330102" description="Holding excitation of the triceps of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[33].K_integral[1]" valueReference="1330201" description="LQI gain Kξ of the biceps of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[33].K_integral[2]" valueReference="1330202" description="LQI gain Kξ of the triceps of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[33].x_op[1]" valueReference="1330301" description="Operating state θ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[33].x_op[2]" valueReference="1330302" description="Operating state θ̇ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[33].x_op[3]" valueReference="1330303" description="Operating state Ft1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[33].x_op[4]" valueReference="1330304" description="Operating state Ft2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[33].x_op[5]" valueReference="1330305" description="Operating state l̇m1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[33].x_op[6]" valueReference="1330306" description="Operating state l̇m2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[33].x_op[7]" valueReference="1330307" description="Operating state a1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[33].x_op[8]" valueReference="1330308" description="Operating state a2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[33].K[1,1]" valueReference="1331101" description="Gain of the biceps on θ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[33].K[1,2]" valueReference="1331102" description="Gain of the biceps on θ̇ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[33].K[1,3]" valueReference="1331103" description="Gain of the biceps on Ft1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[33].K[1,4]" valueReference="1331104" description="Gain of the biceps on Ft2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[33].K[1,5]" valueReference="1331105" description="Gain of the biceps on l̇m1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[33].K[1,6]" valueReference="1331106" description="Gain of the biceps on l̇m2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[33].K[1,7]" valueReference="1331107" description="Gain of the biceps on a1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[33].K[1,8]" valueReference="1331108" description="Gain of the biceps on a2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[33].K[2,1]" valueReference="1331201" description="Gain of the triceps on θ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[33].K[2,2]" valueReference="1331202" description="Gain of the triceps on θ̇ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[33].K[2,3]" valueReference="1331203" description="Gain of the triceps on Ft1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[33].K[2,4]" valueReference="1331204" description="Gain of the triceps on Ft2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[33].K[2,5]" valueReference="1331205" description="Gain of the triceps on l̇m1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[33].K[2,6]" valueReference="1331206" description="Gain of the triceps on l̇m2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[33].K[2,7]" valueReference="1331207" description="Gain of the triceps on a1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[33].K[2,8]" valueReference="1331208" description="Gain of the triceps on a2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[34].angle" valueReference="1340000" description="Angle of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[34].u_op[1]" valueReference="1340101" description="Holding excitation of the biceps of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[34].u_op[2]" valueReference="1340102" description="Holding excitation of the triceps of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[34].K_integral[1]" valueReference="1340201" description="LQI gain Kξ of the biceps of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[34].K_integral[2]" valueReference="1340202" description="LQI gain Kξ of the triceps of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[34].x_op[1]" valueReference="1340301" description="Operating state θ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[34].x_op[2]" valueReference="1340302" description="Operating state θ̇ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[34].x_op[3]" valueReference="1340303" description="Operating state Ft1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[34].x_op[4]" valueReference="1340304" description="Operating state Ft2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[34].x_op[5]" valueReference="1340305" description="Operating state l̇m1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[34].x_op[6]" valueReference="1340306" description="Operating state l̇m2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[34].x_op[7]" valueReference="1340307" description="Operating state a1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[34].x_op[8]" valueReference="1340308" description="Operating state a2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[34].K[1,1]" valueReference="1341101" description="Gain of the biceps on θ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[34].K[1,2]" valueReference="1341102" description="Gain of the biceps on θ̇ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[34].K[1,3]" valueReference="1341103" description="Gain of the biceps on Ft1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[34].K[1,4]" valueReference="1341104" description="Gain of the biceps on Ft2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[34].K[1,5]" valueReference="1341105" description="Gain of the biceps on l̇m1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[34].K[1,6]" valueReference="1341106" description="Gain of the biceps on l̇m2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[34].K[1,7]" valueReference="1341107" description="Gain of the biceps on a1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[34].K[1,8]" valueReference="1341108" description="Gain of the biceps on a2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[34].K[2,1]" valueReference="1341201" description="Gain of the triceps on θ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[34].K[2,2]" valueReference="1341202" description="Gain of the triceps on θ̇ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[34].K[2,3]" valueReference="1341203" description="Gain of the triceps on Ft1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[34].K[2,4]" valueReference="1341204" description="Gain of the triceps on Ft2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[34].K[2,5]" valueReference="1341205" description="Gain of the triceps on l̇m1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[34].K[2,6]" valueReference="1341206" description="Gain of the triceps on l̇m2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[34].K[2,7]" valueReference="1341207" description="Gain of the triceps on a1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[34].K[2,8]" valueReference="1341208" description="Gain of the triceps on a2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[35].angle" valueReference="1350000" description="Angle of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[35].u_op[1]" valueReference="1350101" description="Holding excitation of the biceps of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[35].u_op[2]" valueReference="1350102" description="Holding excitation of the triceps of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[35].K_integral[1]" valueReference="1350201" description="LQI gain Kξ of the biceps of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[35].K_integral[2]" valueReference="1350202" description="LQI gain Kξ of the triceps of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[35].x_op[1]" valueReference="1350301" description="Operating state θ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[35].x_op[2]" valueReference="1350302" description="Operating state θ̇ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[35].x_op[3]" valueReference="1350303" description="Operating state Ft1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[35].x_op[4]" valueReference="1350304" description="Operating state Ft2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[35].x_op[5]" valueReference="1350305" description="Operating state l̇m1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[35].x_op[6]" valueReference="1350306" description="Operating state l̇m2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[35].x_op[7]" valueReference="1350307" description="Operating state a1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[35].x_op[8]" valueReference="1350308" description="Operating state a2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[35].K[1,1]" valueReference="1351101" description="Gain of the biceps on θ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[35].K[1,2]" valueReference="1351102" description="Gain of the biceps on θ̇ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[35].K[1,3]" valueReference="1351103" description="Gain of the biceps on Ft1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[35].K[1,4]" valueReference="1351104" description="Gain of the biceps on Ft2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[35].K[1,5]" valueReference="1351105" description="Gain of the biceps on l̇m1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[35].K[1,6]" valueReference="1351106" description="Gain of the biceps on l̇m2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[35].K[1,7]" valueReference="1351107" description="Gain of the biceps on a1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[35].K[1,8]" valueReference="1351108" description="Gain of the biceps on a2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[35].K[2,1]" valueReference="1351201" description="Gain of the triceps on θ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[35].K[2,2]" valueReference="1351202" description="Gain of the triceps on θ̇ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[35].K[2,3]" valueReference="1351203" description="Gain of the triceps on Ft1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[35].K[2,4]" valueReference="1351204" description="Gain of the triceps on Ft2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[35].K[2,5]" valueReference="1351205" description="Gain of the triceps on l̇m1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[35].K[2,6]" valueReference="1351206" description="Gain of the triceps on l̇m2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[35].K[2,7]" valueReference="1351207" description="Gain of the triceps on a1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[35].K[2,8]" valueReference="1351208" description="Gain of the triceps on a2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[36].angle" valueReference="1360000" description="Angle of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[36].u_op[1]" valueReference="1360101" description="Holding excitation of the biceps of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[36].u_op[2]" valueReference="1360102" description="Holding excitation of the triceps of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[36].K_integral[1]" valueReference="1360201" description="LQI gain Kξ of the biceps of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[36].K_integral[2]" valueReference="1360202" description="LQI gain Kξ of the triceps of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[36].x_op[1]" valueReference="1360301" description="Operating state θ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[36].x_op[2]" valueReference="1360302" description="Operating state θ̇ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[36].x_op[3]" valueReference="1360303" description="Operating state Ft1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[36].x_op[4]" valueReference="1360304" description="Operating state Ft2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[36].x_op[5]" valueReference="1360305" description="Operating state l̇m1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[36].x_op[6]" valueReference="1360306" description="Operating state l̇m2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[36].x_op[7]" valueReference="1360307" description="Operating state a1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[36].x_op[8]" valueReference="1360308" description="Operating state a2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[36].K[1,1]" valueReference="1361101" description="Gain of the biceps on θ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[36].K[1,2]" valueReference="1361102" description="Gain of the biceps on θ̇ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[36].K[1,3]" valueReference="1361103" description="Gain of the biceps on Ft1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[36].K[1,4]" valueReference="1361104" description="Gain of the biceps on Ft2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[36].K[1,5]" valueReference="1361105" description="Gain of the biceps on l̇m1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[36].K[1,6]" valueReference="1361106" description="Gain of the biceps on l̇m2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[36].K[1,7]" valueReference="1361107" description="Gain of the biceps on a1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[36].K[1,8]" valueReference="1361108" description="Gain of the biceps on a2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[36].K[2,1]" valueReference="1361201" description="Gain of the triceps on θ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[36].K[2,2]" valueReference="1361202" description="Gain of the triceps on θ̇ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[36].K[2,3]" valueReference="1361203" description="Gain of the triceps on Ft1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[36].K[2,4]" valueReference="1361204" description="Gain of the triceps on Ft2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[36].K[2,5]" valueReference="1361205" description="Gain of the triceps on l̇m1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[36].K[2,6]" valueReference="1361206" description="Gain of the triceps on l̇m2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[36].K[2,7]" valueReference="1361207" description="Gain of the triceps on a1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[36].K[2,8]" valueReference="1361208" description="Gain of the triceps on a2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[37].angle" valueReference="1370000" description="Angle of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[37].u_op[1]" valueReference="1370101" description="Holding excitation of the biceps of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[37].u_op[2]" valueReference="1370102" description="Holding excitation of the triceps of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[37].K_integral[1]" valueReference="1370201" description="LQI gain Kξ of the biceps of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[37].K_integral[2]" valueReference="1370202" description="LQI gain Kξ of the triceps of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[37].x_op[1]" valueReference="1370301" description="Operating state θ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[37].x_op[2]" valueReference="1370302" description="Operating state θ̇ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[37].x_op[3]" valueReference="1370303" description="Operating state Ft1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[37].x_op[4]" valueReference="1370304" description="Operating state Ft2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[37].x_op[5]" valueReference="1370305" description="Operating state l̇m1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[37].x_op[6]" valueReference="1370306" description="Operating state l̇m2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[37].x_op[7]" valueReference="1370307" description="Operating state a1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[37].x_op[8]" valueReference="1370308" description="Operating state a2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[37].K[1,1]" valueReference="1371101" description="Gain of the biceps on θ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[37].K[1,2]" valueReference="1371102" description="Gain of the biceps on θ̇ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[37].K[1,3]" valueReference="1371103" description="Gain of the biceps on Ft1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[37].K[1,4]" valueReference="1371104" description="Gain of the biceps on Ft2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[37].K[1,5]" valueReference="1371105" description="Gain of the biceps on l̇m1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[37].K[1,6]" valueReference="1371106" description="Gain of the biceps on l̇m2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[37].K[1,7]" valueReference="1371107" description="Gain of the biceps on a1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[37].K[1,8]" valueReference="1371108" description="Gain of the biceps on a2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[37].K[2,1]" valueReference="1371201" description="Gain of the triceps on θ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[37].K[2,2]" valueReference="1371202" description="Gain of the triceps on θ̇ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[37].K[2,3]" valueReference="1371203" description="Gain of the triceps on Ft1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[37].K[2,4]" valueReference="1371204" description="Gain of the triceps on Ft2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[37].K[2,5]" valueReference="1371205" description="Gain of the triceps on l̇m1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[37].K[2,6]" valueReference="1371206" description="Gain of the triceps on l̇m2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[37].K[2,7]" valueReference="1371207" description="Gain of the triceps on a1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[37].K[2,8]" valueReference="1371208" description="Gain of the triceps on a2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[38].angle" valueReference="1380000" description="Angle of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[38].u_op[1]" valueReference="1380101" description="Holding excitation of the biceps of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[38].u_op[2]" valueReference="1380102" description="Holding excitation of the triceps of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[38].K_integral[1]" valueReference="1380201" description="LQI gain Kξ of the biceps of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[38].K_integral[2]" valueReference="1380202" description="LQI gain Kξ of the triceps of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[38].x_op[1]" valueReference="1380301" description="Operating state θ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[38].x_op[2]" valueReference="1380302" description="Operating state θ̇ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[38].x_op[3]" valueReference="1380303" description="Operating state Ft1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[38].x_op[4]" valueReference="1380304" description="Operating state Ft2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[38].x_op[5]" valueReference="1380305" description="Operating state l̇m1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[38].x_op[6]" valueReference="1380306" description="Operating state l̇m2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[38].x_op[7]" valueReference="1380307" description="Operating state a1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[38].x_op[8]" valueReference="1380308" description="Operating state a2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[38].K[1,1]" valueReference="1381101" description="Gain of the biceps on θ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[38].K[1,2]" valueReference="1381102" description="Gain of the biceps on θ̇ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[38].K[1,3]" valueReference="1381103" description="Gain of the biceps on Ft1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[38].K[1,4]" valueReference="1381104" description="Gain of the biceps on Ft2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[38].K[1,5]" valueReference="1381105" description="Gain of the biceps on l̇m1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[38].K[1,6]" valueReference="1381106" description="Gain of the biceps on l̇m2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[38].K[1,7]" valueReference="1381107" description="Gain of the biceps on a1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[38].K[1,8]" valueReference="1381108" description="Gain of the biceps on a2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[38].K[2,1]" valueReference="1381201" description="Gain of the triceps on θ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[38].K[2,2]" valueReference="1381202" description="Gain of the triceps on θ̇ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[38].K[2,3]" valueReference="1381203" description="Gain of the triceps on Ft1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[38].K[2,4]" valueReference="1381204" description="Gain of the triceps on Ft2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[38].K[2,5]" valueReference="1381205" description="Gain of the triceps on l̇m1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[38].K[2,6]" valueReference="1381206" description="Gain of the triceps on l̇m2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[38].K[2,7]" valueReference="1381207" description="Gain of the triceps on a1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[38].K[2,8]" valueReference="1381208" description="Gain of the triceps on a2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[39].angle" valueReference="1390000" description="Angle of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[39].u_op[1]" valueReference="1390101" description="Holding excitation of the biceps of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[39].u_op[2]" valueReference="1390102" description="Holding excitation of the triceps of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[39].K_integral[1]" valueReference="1390201" description="LQI gain Kξ of the biceps of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[39].K_integral[2]" valueReference="1390202" description="LQI gain Kξ of the triceps of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[39].x_op[1]" valueReference="1390301" description="Operating state θ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[39].x_op[2]" valueReference="1390302" description="Operating state θ̇ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[39].x_op[3]" valueReference="1390303" description="Operating state Ft1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[39].x_op[4]" valueReference="1390304" description="Operating state Ft2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[39].x_op[5]" valueReference="1390305" description="Operating state l̇m1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[39].x_op[6]" valueReference="1390306" description="Operating state l̇m2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[39].x_op[7]" valueReference="1390307" description="Operating state a1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[39].x_op[8]" valueReference="1390308" description="Operating state a2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[39].K[1,1]" valueReference="1391101" description="Gain of the biceps on θ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[39].K[1,2]" valueReference="1391102" description="Gain of the biceps on θ̇ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[39].K[1,3]" valueReference="1391103" description="Gain of the biceps on Ft1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[39].K[1,4]" valueReference="1391104" description="Gain of the biceps on Ft2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[39].K[1,5]" valueReference="1391105" description="Gain of the biceps on l̇m1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[39].K[1,6]" valueReference="1391106" description="Gain of the biceps on l̇m2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[39].K[1,7]" valueReference="1391107" description="Gain of the biceps on a1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[39].K[1,8]" valueReference="1391108" description="Gain of the biceps on a2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[39].K[2,1]" valueReference="1391201" description="Gain of the triceps on θ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[39].K[2,2]" valueReference="1391202" description="Gain of the triceps on θ̇ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[39].K[2,3]" valueReference="1391203" description="Gain of the triceps on Ft1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[39].K[2,4]" valueReference="1391204" description="Gain of the triceps on Ft2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[39].K[2,5]" valueReference="1391205" description="Gain of the triceps on l̇m1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[39].K[2,6]" valueReference="1391206" description="Gain of the triceps on l̇m2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[39].K[2,7]" valueReference="1391207" description="Gain of the triceps on a1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[39].K[2,8]" valueReference="1391208" description="Gain of the triceps on a2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[40].angle" valueReference="1400000" description="Angle of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[40].u_op[1]" valueReference="1400101" description="Holding excitation of the biceps of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[40].u_op[2]" valueReference="1400102" description="Holding excitation of the triceps of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[40].K_integral[1]" valueReference="1400201" description="LQI gain Kξ of the biceps of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[40].K_integral[2]" valueReference="1400202" description="LQI gain Kξ of the triceps of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[40].x_op[1]" valueReference="1400301" description="Operating state θ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[40].x_op[2]" valueReference="1400302" description="Operating state θ̇ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[40].x_op[3]" valueReference="1400303" description="Operating state Ft1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[40].x_op[4]" valueReference="1400304" description="Operating state Ft2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[40].x_op[5]" valueReference="1400305" description="Operating state l̇m1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[40].x_op[6]" valueReference="1400306" description="Operating state l̇m2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[40].x_op[7]" valueReference="1400307" description="Operating state a1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[40].x_op[8]" valueReference="1400308" description="Operating state a2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[40].K[1,1]" valueReference="1401101" description="Gain of the biceps on θ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[40].K[1,2]" valueReference="1401102" description="Gain of the biceps on θ̇ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[40].K[1,3]" valueReference="1401103" description="Gain of the biceps on Ft1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[40].K[1,4]" valueReference="1401104" description="Gain of the biceps on Ft2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[40].K[1,5]" valueReference="1401105" description="Gain of the biceps on l̇m1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[40].K[1,6]" valueReference="1401106" description="Gain of the biceps on l̇m2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[40].K[1,7]" valueReference="1401107" description="Gain of the biceps on a1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[40].K[1,8]" valueReference="1401108" description="Gain of the biceps on a2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[40].K[2,1]" valueReference="1401201" description="Gain of the triceps on θ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[40].K[2,2]" valueReference="1401202" description="Gain of the triceps on θ̇ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[40].K[2,3]" valueReference="1401203" description="Gain of the triceps on Ft1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[40].K[2,4]" valueReference="1401204" description="Gain of the triceps on Ft2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[40].K[2,5]" valueReference="1401205" description="Gain of the triceps on l̇m1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[40].K[2,6]" valueReference="1401206" description="Gain of the triceps on l̇m2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[40].K[2,7]" valueReference="1401207" description="Gain of the triceps on a1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[40].K[2,8]" valueReference="1401208" description="Gain of the triceps on a2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[41].angle" valueReference="1410000" description="Angle of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[41].u_op[1]" valueReference="1410101" description="Holding excitation of the biceps of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[41].u_op[2]" valueReference="1410102" description="Holding excitation of the triceps of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[41].K_integral[1]" valueReference="1410201" description="LQI gain Kξ of the biceps of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[41].K_integral[2]" valueReference="1410202" description="LQI gain Kξ of the triceps of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[41].x_op[1]" valueReference="1410301" description="Operating state θ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[41].x_op[2]" valueReference="1410302" description="Operating state θ̇ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[41].x_op[3]" valueReference="1410303" description="Operating state Ft1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[41].x_op[4]" valueReference="1410304" description="Operating state Ft2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[41].x_op[5]" valueReference="1410305" description="Operating state l̇m1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[41].x_op[6]" valueReference="1410306" description="Operating state l̇m2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[41].x_op[7]" valueReference="1410307" description="Operating state a1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[41].x_op[8]" valueReference="1410308" description="Operating state a2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[41].K[1,1]" valueReference="1411101" description="Gain of the biceps on θ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[41].K[1,2]" valueReference="1411102" description="Gain of the biceps on θ̇ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[41].K[1,3]" valueReference="1411103" description="Gain of the biceps on Ft1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[41].K[1,4]" valueReference="1411104" description="Gain of the biceps on Ft2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[41].K[1,5]" valueReference="1411105" description="Gain of the biceps on l̇m1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[41].K[1,6]" valueReference="1411106" description="Gain of the biceps on l̇m2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[41].K[1,7]" valueReference="1411107" description="Gain of the biceps on a1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[41].K[1,8]" valueReference="1411108" description="Gain of the biceps on a2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[41].K[2,1]" valueReference="1411201" description="Gain of the triceps on θ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[41].K[2,2]" valueReference="1411202" description="Gain of the triceps on θ̇ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[41].K[2,3]" valueReference="1411203" description="Gain of the triceps on Ft1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[41].K[2,4]" valueReference="1411204" description="Gain of the triceps on Ft2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[41].K[2,5]" valueReference="1411205" description="Gain of the triceps on l̇m1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[41].K[2,6]" valueReference="1411206" description="Gain of the triceps on l̇m2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[41].K[2,7]" valueReference="1411207" description="Gain of the triceps on a1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[41].K[2,8]" valueReference="1411208" description="Gain of the triceps on a2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[42].angle" valueReference="1420000" description="Angle of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[42].u_op[1]" valueReference="1420101" description="Holding excitation of the biceps of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[42].u_op[2]" valueReference="1420102" description="Holding excitation of the triceps of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[42].K_integral[1]" valueReference="1420201" description="LQI gain Kξ of the biceps of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[42].K_integral[2]" valueReference="1420202" description="LQI gain Kξ of the triceps of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[42].x_op[1]" valueReference="1420301" description="Operating state θ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[42].x_op[2]" valueReference="1420302" description="Operating state θ̇ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[42].x_op[3]" valueReference="1420303" description="Operating state Ft1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[42].x_op[4]" valueReference="1420304" description="Operating state Ft2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[42].x_op[5]" valueReference="1420305" description="Operating state l̇m1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[42].x_op[6]" valueReference="1420306" description="Operating state l̇m2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[42].x_op[7]" valueReference="1420307" description="Operating state a1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[42].x_op[8]" valueReference="1420308" description="Operating state a2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[42].K[1,1]" valueReference="1421101" description="Gain of the biceps on θ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[42].K[1,2]" valueReference="1421102" description="Gain of the biceps on θ̇ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[42].K[1,3]" valueReference="1421103" description="Gain of the biceps on Ft1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[42].K[1,4]" valueReference="1421104" description="Gain of the biceps on Ft2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[42].K[1,5]" valueReference="1421105" description="Gain of the biceps on l̇m1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[42].K[1,6]" valueReference="1421106" description="Gain of the biceps on l̇m2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[42].K[1,7]" valueReference="1421107" description="Gain of the biceps on a1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[42].K[1,8]" valueReference="1421108" description="Gain of the biceps on a2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[42].K[2,1]" valueReference="1421201" description="Gain of the triceps on θ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[42].K[2,2]" valueReference="1421202" description="Gain of the triceps on θ̇ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[42].K[2,3]" valueReference="1421203" description="Gain of the triceps on Ft1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[42].K[2,4]" valueReference="1421204" description="Gain of the triceps on Ft2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[42].K[2,5]" valueReference="1421205" description="Gain of the triceps on l̇m1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[42].K[2,6]" valueReference="1421206" description="Gain of the triceps on l̇m2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[42].K[2,7]" valueReference="1421207" description="Gain of the triceps on a1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[42].K[2,8]" valueReference="1421208" description="Gain of the triceps on a2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[43].angle" valueReference="1430000" description="Angle of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[43].u_op[1]" valueReference="1430101" description="Holding excitation of the biceps of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[43].u_op[2]" valueReference="1430102" description="Holding excitation of the triceps of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[43].K_integral[1]" valueReference="1430201" description="LQI gain Kξ of the biceps of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[43].K_integral[2]" valueReference="1430202" description="LQI gain Kξ of the triceps of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[43].x_op[1]" valueReference="1430301" description="Operating state θ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[43].x_op[2]" valueReference="1430302" description="Operating state θ̇ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[43].x_op[3]" valueReference="1430303" description="Operating state Ft1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[43].x_op[4]" valueReference="1430304" description="Operating state Ft2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[43].x_op[5]" valueReference="1430305" description="Operating state l̇m1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[43].x_op[6]" valueReference="1430306" description="Operating state l̇m2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[43].x_op[7]" valueReference="1430307" description="Operating state a1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[43].x_op[8]" valueReference="1430308" description="Operating state a2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[43].K[1,1]" valueReference="1431101" description="Gain of the biceps on θ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[43].K[1,2]" valueReference="1431102" description="Gain of the biceps on θ̇ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[43].K[1,3]" valueReference="1431103" description="Gain of the biceps on Ft1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[43].K[1,4]" valueReference="1431104" description="Gain of the biceps on Ft2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[43].K[1,5]" valueReference="1431105" description="Gain of the biceps on l̇m1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[43].K[1,6]" valueReference="1431106" description="Gain of the biceps on l̇m2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[43].K[1,7]" valueReference="1431107" description="Gain of the biceps on a1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[43].K[1,8]" valueReference="1431108" description="Gain of the biceps on a2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[43].K[2,1]" valueReference="1431201" description="Gain of the triceps on θ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[43].K[2,2]" valueReference="1431202" description="Gain of the triceps on θ̇ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[43].K[2,3]" valueReference="1431203" description="Gain of the triceps on Ft1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[43].K[2,4]" valueReference="1431204" description="Gain of the triceps on Ft2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[43].K[2,5]" valueReference="1431205" description="Gain of the triceps on l̇m1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[43].K[2,6]" valueReference="1431206" description="Gain of the triceps on l̇m2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[43].K[2,7]" valueReference="1431207" description="Gain of the triceps on a1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[43].K[2,8]" valueReference="1431208" description="Gain of the triceps on a2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[44].angle" valueReference="1440000" description="Angle of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[44].u_op[1]" valueReference="1440101" description="Holding excitation of the biceps of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[44].u_op[2]" valueReference="1440102" description="Holding excitation of the triceps of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[44].K_integral[1]" valueReference="1440201" description="LQI gain Kξ of the biceps of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[44].K_integral[2]" valueReference="1440202" description="LQI gain Kξ of the triceps of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[44].x_op[1]" valueReference="1440301" description="Operating state θ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[44].x_op[2]" valueReference="1440302" description="Operating state θ̇ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[44].x_op[3]" valueReference="1440303" description="Operating state Ft1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[44].x_op[4]" valueReference="1440304" description="Operating state Ft2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[44].x_op[5]" valueReference="1440305" description="Operating state l̇m1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[44].x_op[6]" valueReference="1440306" description="Operating state l̇m2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[44].x_op[7]" valueReference="1440307" description="Operating state a1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[44].x_op[8]" valueReference="1440308" description="Operating state a2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[44].K[1,1]" valueReference="1441101" description="Gain of the biceps on θ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[44].K[1,2]" valueReference="1441102" description="Gain of the biceps on θ̇ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[44].K[1,3]" valueReference="1441103" description="Gain of the biceps on Ft1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[44].K[1,4]" valueReference="1441104" description="Gain of the biceps on Ft2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[44].K[1,5]" valueReference="1441105" description="Gain of the biceps on l̇m1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[44].K[1,6]" valueReference="1441106" description="Gain of the biceps on l̇m2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[44].K[1,7]" valueReference="1441107" description="Gain of the biceps on a1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[44].K[1,8]" valueReference="1441108" description="Gain of the biceps on a2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[44].K[2,1]" valueReference="1441201" description="Gain of the triceps on θ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[44].K[2,2]" valueReference="1441202" description="Gain of the triceps on θ̇ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[44].K[2,3]" valueReference="1441203" description="Gain of the triceps on Ft1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[44].K[2,4]" valueReference="1441204" description="Gain of the triceps on Ft2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[44].K[2,5]" valueReference="1441205" description="Gain of the triceps on l̇m1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[44].K[2,6]" valueReference="1441206" description="Gain of the triceps on l̇m2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[44].K[2,7]" valueReference="1441207" description="Gain of the triceps on a1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[44].K[2,8]" valueReference="1441208" description="Gain of the triceps on a2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[45].angle" valueReference="1450000" description="Angle of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[45].u_op[1]" valueReference="1450101" description="Holding excitation of the biceps of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[45].u_op[2]" valueReference="1450102" description="Holding excitation of the triceps of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[45].K_integral[1]" valueReference="1450201" description="LQI gain Kξ of the biceps of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[45].K_integral[2]" valueReference="1450202" description="LQI gain Kξ of the triceps of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[45].x_op[1]" valueReference="1450301" description="Operating state θ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[45].x_op[2]" valueReference="1450302" description="Operating state θ̇ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[45].x_op[3]" valueReference="1450303" description="Operating state Ft1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[45].x_op[4]" valueReference="1450304" description="Operating state Ft2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[45].x_op[5]" valueReference="1450305" description="Operating state l̇m1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[45].x_op[6]" valueReference="1450306" description="Operating state l̇m2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[45].x_op[7]" valueReference="1450307" description="Operating state a1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[45].x_op[8]" valueReference="1450308" description="Operating state a2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[45].K[1,1]" valueReference="1451101" description="Gain of the biceps on θ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[45].K[1,2]" valueReference="1451102" description="Gain of the biceps on θ̇ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[45].K[1,3]" valueReference="1451103" description="Gain of the biceps on Ft1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[45].K[1,4]" valueReference="1451104" description="Gain of the biceps on Ft2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[45].K[1,5]" valueReference="1451105" description="Gain of the biceps on l̇m1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[45].K[1,6]" valueReference="1451106" description="Gain of the biceps on l̇m2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[45].K[1,7]" valueReference="1451107" description="Gain of the biceps on a1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[45].K[1,8]" valueReference="1451108" description="Gain of the biceps on a2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[45].K[2,1]" valueReference="1451201" description="Gain of the triceps on θ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[45].K[2,2]" valueReference="1451202" description="Gain of the triceps on θ̇ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[45].K[2,3]" valueReference="1451203" description="Gain of the triceps on Ft1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[45].K[2,4]" valueReference="1451204" description="Gain of the triceps on Ft2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[45].K[2,5]" valueReference="1451205" description="Gain of the triceps on l̇m1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[45].K[2,6]" valueReference="1451206" description="Gain of the triceps on l̇m2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[45].K[2,7]" valueReference="1451207" description="Gain of the triceps on a1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[45].K[2,8]" valueReference="1451208" description="Gain of the triceps on a2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[46].angle" valueReference="1460000" description="Angle of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[46].u_op[1]" valueReference="1460101" description="Holding excitation of the biceps of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[46].u_op[2]" valueReference="1460102" description="Holding excitation of the triceps of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[46].K_integral[1]" valueReference="1460201" description="LQI gain Kξ of the biceps of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[46].K_integral[2]" valueReference="1460202" description="LQI gain Kξ of the triceps of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[46].x_op[1]" valueReference="1460301" description="Operating state θ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[46].x_op[2]" valueReference="1460302" description="Operating state θ̇ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[46].x_op[3]" valueReference="1460303" description="Operating state Ft1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[46].x_op[4]" valueReference="1460304" description="Operating state Ft2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[46].x_op[5]" valueReference="1460305" description="Operating state l̇m1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[46].x_op[6]" valueReference="1460306" description="Operating state l̇m2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[46].x_op[7]" valueReference="1460307" description="Operating state a1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[46].x_op[8]" valueReference="1460308" description="Operating state a2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[46].K[1,1]" valueReference="1461101" description="Gain of the biceps on θ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[46].K[1,2]" valueReference="1461102" description="Gain of the biceps on θ̇ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[46].K[1,3]" valueReference="1461103" description="Gain of the biceps on Ft1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[46].K[1,4]" valueReference="1461104" description="Gain of the biceps on Ft2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[46].K[1,5]" valueReference="1461105" description="Gain of the biceps on l̇m1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[46].K[1,6]" valueReference="1461106" description="Gain of the biceps on l̇m2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[46].K[1,7]" valueReference="1461107" description="Gain of the biceps on a1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[46].K[1,8]" valueReference="1461108" description="Gain of the biceps on a2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[46].K[2,1]" valueReference="1461201" description="Gain of the triceps on θ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[46].K[2,2]" valueReference="1461202" description="Gain of the triceps on θ̇ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[46].K[2,3]" valueReference="1461203" description="Gain of the triceps on Ft1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[46].K[2,4]" valueReference="1461204" description="Gain of the triceps on Ft2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[46].K[2,5]" valueReference="1461205" description="Gain of the triceps on l̇m1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[46].K[2,6]" valueReference="1461206" description="Gain of the triceps on l̇m2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[46].K[2,7]" valueReference="1461207" description="Gain of the triceps on a1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[46].K[2,8]" valueReference="1461208" description="Gain of the triceps on a2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[47].angle" valueReference="1470000" description="Angle of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[47].u_op[1]" valueReference="1470101" description="Holding excitation of the biceps of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[47].u_op[2]" valueReference="1470102" description="Holding excitation of the triceps of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[47].K_integral[1]" valueReference="1470201" description="LQI gain Kξ of the biceps of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[47].K_integral[2]" valueReference="1470202" description="LQI gain Kξ of the triceps of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[47].x_op[1]" valueReference="1470301" description="Operating state θ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[47].x_op[2]" valueReference="1470302" description="Operating state θ̇ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[47].x_op[3]" valueReference="1470303" description="Operating state Ft1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[47].x_op[4]" valueReference="1470304" description="Operating state Ft2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[47].x_op[5]" valueReference="1470305" description="Operating state l̇m1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[47].x_op[6]" valueReference="1470306" description="Operating state l̇m2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[47].x_op[7]" valueReference="1470307" description="Operating state a1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[47].x_op[8]" valueReference="1470308" description="Operating state a2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[47].K[1,1]" valueReference="1471101" description="Gain of the biceps on θ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[47].K[1,2]" valueReference="1471102" description="Gain of the biceps on θ̇ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[47].K[1,3]" valueReference="1471103" description="Gain of the biceps on Ft1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[47].K[1,4]" valueReference="1471104" description="Gain of the biceps on Ft2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[47].K[1,5]" valueReference="1471105" description="Gain of the biceps on l̇m1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[47].K[1,6]" valueReference="1471106" description="Gain of the biceps on l̇m2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[47].K[1,7]" valueReference="1471107" description="Gain of the biceps on a1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[47].K[1,8]" valueReference="1471108" description="Gain of the biceps on a2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[47].K[2,1]" valueReference="1471201" description="Gain of the triceps on θ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[47].K[2,2]" valueReference="1471202" description="Gain of the triceps on θ̇ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[47].K[2,3]" valueReference="1471203" description="Gain of the triceps on Ft1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[47].K[2,4]" valueReference="1471204" description="Gain of the triceps on Ft2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[47].K[2,5]" valueReference="1471205" description="Gain of the triceps on l̇m1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[47].K[2,6]" valueReference="1471206" description="Gain of the triceps on l̇m2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[47].K[2,7]" valueReference="1471207" description="Gain of the triceps on a1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[47].K[2,8]" valueReference="1471208" description="Gain of the triceps on a2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[48].angle" valueReference="1480000" description="Angle of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[48].u_op[1]" valueReference="1480101" description="Holding excitation of the biceps of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[48].u_op[2]" valueReference="1480102" description="Holding excitation of the triceps of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[48].K_integral[1]" valueReference="1480201" description="LQI gain Kξ of the biceps of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[48].K_integral[2]" valueReference="1480202" description="LQI gain Kξ of the triceps of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngleIntegral"/>
    <Float64 name="schedule[48].x_op[1]" valueReference="1480301" description="Operating state θ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Angle"/>
    <Float64 name="schedule[48].x_op[2]" valueReference="1480302" description="Operating state θ̇ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="schedule[48].x_op[3]" valueReference="1480303" description="Operating state Ft1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[48].x_op[4]" valueReference="1480304" description="Operating state Ft2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Force"/>
    <Float64 name="schedule[48].x_op[5]" valueReference="1480305" description="Operating state l̇m1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[48].x_op[6]" valueReference="1480306" description="Operating state l̇m2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Velocity"/>
    <Float64 name="schedule[48].x_op[7]" valueReference="1480307" description="Operating state a1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[48].x_op[8]" valueReference="1480308" description="Operating state a2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[48].K[1,1]" valueReference="1481101" description="Gain of the biceps on θ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[48].K[1,2]" valueReference="1481102" description="Gain of the biceps on θ̇ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[48].K[1,3]" valueReference="1481103" description="Gain of the biceps on Ft1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[48].K[1,4]" valueReference="1481104" description="Gain of the biceps on Ft2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[48].K[1,5]" valueReference="1481105" description="Gain of the biceps on l̇m1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[48].K[1,6]" valueReference="1481106" description="Gain of the biceps on l̇m2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[48].K[1,7]" valueReference="1481107" description="Gain of the biceps on a1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[48].K[1,8]" valueReference="1481108" description="Gain of the biceps on a2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[48].K[2,1]" valueReference="1481201" description="Gain of the triceps on θ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngle"/>
    <Float64 name="schedule[48].K[2,2]" valueReference="1481202" description="Gain of the triceps on θ̇ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerAngularVelocity"/>
    <Float64 name="schedule[48].K[2,3]" valueReference="1481203" description="Gain of the triceps on Ft1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[48].K[2,4]" valueReference="1481204" description="Gain of the triceps on Ft2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerForce"/>
    <Float64 name="schedule[48].K[2,5]" valueReference="1481205" description="Gain of the triceps on l̇m1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[48].K[2,6]" valueReference="1481206" description="Gain of the triceps on l̇m2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="GainPerVelocity"/>
    <Float64 name="schedule[48].K[2,7]" valueReference="1481207" description="Gain of the triceps on a1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
    <Float64 name="schedule[48].K[2,8]" valueReference="1481208" description="Gain of the triceps on a2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Dimensionless"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="11 12 13 14 15 16 17 18 540 541" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="2" dependencies="11 12 13 14 15 16 17 18 540 541" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="552" dependencies=""/>
    <InitialUnknown valueReference="1" dependencies="11 12 13 14 15 16 17 18 100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 540 541 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="2" dependencies="11 12 13 14 15 16 17 18 100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 540 541 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="552" dependencies=""/>
    <InitialUnknown valueReference="560" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="561" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="600" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="601" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="602" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="603" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="604" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="605" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="606" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="607" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="608" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="609" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="610" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="611" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="612" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="613" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="614" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="615" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="620" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="621" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="622" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="623" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="624" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="625" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="626" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="627" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="630" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="631" dependencies="100 101 102 103 104 105 110 111 112 113 114 115 116 117 120 121 122 123 124 125 126 127 201 202 203 500 501 502 503 504 505 506 542 543 544 545 546 547 548 549 550 551 553 554 555 556" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="1010000"/>
    <InitialUnknown valueReference="1010101"/>
    <InitialUnknown valueReference="1010102"/>
    <InitialUnknown valueReference="1010201"/>
    <InitialUnknown valueReference="1010202"/>
    <InitialUnknown valueReference="1010301"/>
    <InitialUnknown valueReference="1010302"/>
    <InitialUnknown valueReference="1010303"/>
    <InitialUnknown valueReference="1010304"/>
    <InitialUnknown valueReference="1010305"/>
    <InitialUnknown valueReference="1010306"/>
    <InitialUnknown valueReference="1010307"/>
    <InitialUnknown valueReference="1010308"/>
    <InitialUnknown valueReference="1011101"/>
    <InitialUnknown valueReference="1011102"/>
    <InitialUnknown valueReference="1011103"/>
    <InitialUnknown valueReference="1011104"/>
    <InitialUnknown valueReference="1011105"/>
    <InitialUnknown valueReference="1011106"/>
    <InitialUnknown valueReference="1011107"/>
    <InitialUnknown valueReference="1011108"/>
    <InitialUnknown valueReference="1011201"/>
    <InitialUnknown valueReference="1011202"/>
    <InitialUnknown valueReference="1011203"/>
    <InitialUnknown valueReference="1011204"/>
    <InitialUnknown valueReference="1011205"/>
    <InitialUnknown valueReference="1011206"/>
    <InitialUnknown valueReference="1011207"/>
    <InitialUnknown valueReference="1011208"/>
    <InitialUnknown valueReference="1020000"/>
    <InitialUnknown valueReference="1020101"/>
    <InitialUnknown valueReference="1020102"/>
    <InitialUnknown valueReference="1020201"/>
    <InitialUnknown valueReference="1020202"/>
    <InitialUnknown valueReference="1020301"/>
    <InitialUnknown valueReference="1020302"/>
    <InitialUnknown valueReference="1020303"/>
    <InitialUnknown valueReference="1020304"/>
    <InitialUnknown valueReference="1020305"/>
    <InitialUnknown valueReference="1020306"/>
    <InitialUnknown valueReference="1020307"/>
    <InitialUnknown valueReference="1020308"/>
    <InitialUnknown valueReference="1021101"/>
    <InitialUnknown valueReference="1021102"/>
    <InitialUnknown valueReference="1021103"/>
    <InitialUnknown valueReference="1021104"/>
    <InitialUnknown valueReference="1021105"/>
    <InitialUnknown valueReference="1021106"/>
    <InitialUnknown valueReference="1021107"/>
    <InitialUnknown valueReference="1021108"/>
    <InitialUnknown valueReference="1021201"/>
    <InitialUnknown valueReference="1021202"/>
    <InitialUnknown valueReference="1021203"/>
    <InitialUnknown valueReference="1021204"/>
    <InitialUnknown valueReference="1021205"/>
    <InitialUnknown valueReference="1021206"/>
    <InitialUnknown valueReference="1021207"/>
    <InitialUnknown valueReference="1021208"/>
    <InitialUnknown valueReference="1030000"/>
    <InitialUnknown valueReference="1030101"/>
    <InitialUnknown valueReference="1030102"/>
    <InitialUnknown valueReference="1030201"/>
    <InitialUnknown valueReference="1030202"/>
    <InitialUnknown valueReference="1030301"/>
    <InitialUnknown valueReference="1030302"/>
    <InitialUnknown valueReference="1030303"/>
    <InitialUnknown valueReference="1030304"/>
    <InitialUnknown valueReference="1030305"/>
    <InitialUnknown valueReference="1030306"/>
    <InitialUnknown valueReference="1030307"/>
    <InitialUnknown valueReference="1030308"/>
    <InitialUnknown valueReference="1031101"/>
    <InitialUnknown valueReference="1031102"/>
    <InitialUnknown valueReference="1031103"/>
    <InitialUnknown valueReference="1031104"/>
    <InitialUnknown valueReference="1031105"/>
    <InitialUnknown valueReference="1031106"/>
    <InitialUnknown valueReference="1031107"/>
    <InitialUnknown valueReference="1031108"/>
    <InitialUnknown valueReference="1031201"/>
    <InitialUnknown valueReference="1031202"/>
    <InitialUnknown valueReference="1031203"/>
    <InitialUnknown valueReference="1031204"/>
    <InitialUnknown valueReference="1031205"/>
    <InitialUnknown valueReference="1031206"/>
    <InitialUnknown valueReference="1031207"/>
    <InitialUnknown valueReference="1031208"/>
    <InitialUnknown valueReference="1040000"/>
    <InitialUnknown valueReference="1040101"/>
    <InitialUnknown valueReference="1040102"/>
    <InitialUnknown valueReference="1040201"/>
    <InitialUnknown valueReference="1040202"/>
    <InitialUnknown valueReference="1040301"/>
    <InitialUnknown valueReference="1040302"/>
    <InitialUnknown valueReference="1040303"/>
    <InitialUnknown valueReference="1040304"/>
    <InitialUnknown valueReference="1040305"/>
    <InitialUnknown valueReference="1040306"/>
    <InitialUnknown valueReference="1040307"/>
    <InitialUnknown valueReference="1040308"/>
    <InitialUnknown valueReference="1041101"/>
    <InitialUnknown valueReference="1041102"/>
    <InitialUnknown valueReference="1041103"/>
    <InitialUnknown valueReference="1041104"/>
    <InitialUnknown valueReference="1041105"/>
    <InitialUnknown valueReference="1041106"/>
    <InitialUnknown valueReference="1041107"/>
    <InitialUnknown valueReference="1041108"/>
    <InitialUnknown valueReference="1041201"/>
    <InitialUnknown valueReference="1041202"/>
    <InitialUnknown valueReference="1041203"/>
    <InitialUnknown valueReference="1041204"/>
    <InitialUnknown valueReference="1041205"/>
    <InitialUnknown valueReference="1041206"/>
    <InitialUnknown valueReference="1041207"/>
    <InitialUnknown valueReference="1041208"/>
    <InitialUnknown valueReference="1050000"/>
    <InitialUnknown valueReference="1050101"/>
    <InitialUnknown valueReference="1050102"/>
    <InitialUnknown valueReference="1050201"/>
    <InitialUnknown valueReference="1050202"/>
    <InitialUnknown valueReference="1050301"/>
    <InitialUnknown valueReference="1050302"/>
    <InitialUnknown valueReference="1050303"/>
    <InitialUnknown valueReference="1050304"/>
    <InitialUnknown valueReference="1050305"/>
    <InitialUnknown valueReference="1050306"/>
    <InitialUnknown valueReference="1050307"/>
    <InitialUnknown valueReference="1050308"/>
    <InitialUnknown valueReference="1051101"/>
    <InitialUnknown valueReference="1051102"/>
    <InitialUnknown valueReference="1051103"/>
    <InitialUnknown valueReference="1051104"/>
    <InitialUnknown valueReference="1051105"/>
    <InitialUnknown valueReference="1051106"/>
    <InitialUnknown valueReference="1051107"/>
    <InitialUnknown valueReference="1051108"/>
    <InitialUnknown valueReference="1051201"/>
    <InitialUnknown valueReference="1051202"/>
    <InitialUnknown valueReference="1051203"/>
    <InitialUnknown valueReference="1051204"/>
    <InitialUnknown valueReference="1051205"/>
    <InitialUnknown valueReference="1051206"/>
    <InitialUnknown valueReference="1051207"/>
    <InitialUnknown valueReference="1051208"/>
    <InitialUnknown valueReference="1060000"/>
    <InitialUnknown valueReference="1060101"/>
    <InitialUnknown valueReference="1060102"/>
    <InitialUnknown valueReference="1060201"/>
    <InitialUnknown valueReference="1060202"/>
    <InitialUnknown valueReference="1060301"/>
    <InitialUnknown valueReference="1060302"/>
    <InitialUnknown valueReference="1060303"/>
    <InitialUnknown valueReference="1060304"/>
    <InitialUnknown valueReference="1060305"/>
    <InitialUnknown valueReference="1060306"/>
    <InitialUnknown valueReference="1060307"/>
    <InitialUnknown valueReference="1060308"/>
    <InitialUnknown valueReference="1061101"/>
    <InitialUnknown valueReference="1061102"/>
    <InitialUnknown valueReference="1061103"/>
    <InitialUnknown valueReference="1061104"/>
    <InitialUnknown valueReference="1061105"/>
    <InitialUnknown valueReference="1061106"/>
    <InitialUnknown valueReference="1061107"/>
    <InitialUnknown valueReference="1061108"/>
    <InitialUnknown valueReference="1061201"/>
    <InitialUnknown valueReference="1061202"/>
    <InitialUnknown valueReference="1061203"/>
    <InitialUnknown valueReference="1061204"/>
    <InitialUnknown valueReference="1061205"/>
    <InitialUnknown valueReference="1061206"/>
    <InitialUnknown valueReference="1061207"/>
    <InitialUnknown valueReference="1061208"/>
    <InitialUnknown valueReference="1070000"/>
    <InitialUnknown valueReference="1070101"/>
    <InitialUnknown valueReference="1070102"/>
    <InitialUnknown valueReference="1070201"/>
    <InitialUnknown valueReference="1070202"/>
    <InitialUnknown valueReference="1070301"/>
    <InitialUnknown valueReference="1070302"/>
    <InitialUnknown valueReference="1070303"/>
    <InitialUnknown valueReference="1070304"/>
    <InitialUnknown valueReference="1070305"/>
    <InitialUnknown valueReference="1070306"/>
    <InitialUnknown valueReference="1070307"/>
    <InitialUnknown valueReference="1070308"/>
    <InitialUnknown valueReference="1071101"/>
    <InitialUnknown valueReference="1071102"/>
    <InitialUnknown valueReference="1071103"/>
    <InitialUnknown valueReference="1071104"/>
    <InitialUnknown valueReference="1071105"/>
    <InitialUnknown valueReference="1071106"/>
    <InitialUnknown valueReference="1071107"/>
    <InitialUnknown valueReference="1071108"/>
    <InitialUnknown valueReference="1071201"/>
    <InitialUnknown valueReference="1071202"/>
    <InitialUnknown valueReference="1071203"/>
    <InitialUnknown valueReference="1071204"/>
    <InitialUnknown valueReference="1071205"/>
    <InitialUnknown valueReference="1071206"/>
    <InitialUnknown valueReference="1071207"/>
    <InitialUnknown valueReference="1071208"/>
    <InitialUnknown valueReference="1080000"/>
    <InitialUnknown valueReference="1080101"/>
    <InitialUnknown valueReference="1080102"/>
    <InitialUnknown valueReference="1080201"/>
    <InitialUnknown valueReference="1080202"/>
    <InitialUnknown valueReference="1080301"/>
    <InitialUnknown valueReference="1080302"/>
    <InitialUnknown valueReference="1080303"/>
    <InitialUnknown valueReference="1080304"/>
    <InitialUnknown valueReference="1080305"/>
    <InitialUnknown valueReference="1080306"/>
    <InitialUnknown valueReference="1080307"/>
    <InitialUnknown valueReference="1080308"/>
    <InitialUnknown valueReference="1081101"/>
    <InitialUnknown valueReference="1081102"/>
    <InitialUnknown valueReference="1081103"/>
    <InitialUnknown valueReference="1081104"/>
    <InitialUnknown valueReference="1081105"/>
    <InitialUnknown valueReference="1081106"/>
    <InitialUnknown valueReference="1081107"/>
    <InitialUnknown valueReference="1081108"/>
    <InitialUnknown valueReference="1081201"/>
    <InitialUnknown valueReference="1081202"/>
    <InitialUnknown valueReference="1081203"/>
    <InitialUnknown valueReference="1081204"/>
    <InitialUnknown valueReference="1081205"/>
    <InitialUnknown valueReference="1081206"/>
    <InitialUnknown valueReference="1081207"/>
    <InitialUnknown valueReference="1081208"/>
    <InitialUnknown valueReference="1090000"/>
    <InitialUnknown valueReference="1090101"/>
    <InitialUnknown valueReference="1090102"/>
    <InitialUnknown valueReference="1090201"/>
    <InitialUnknown valueReference="1090202"/>
    <InitialUnknown valueReference="1090301"/>
    <InitialUnknown valueReference="1090302"/>
    <InitialUnknown valueReference="1090303"/>
    <InitialUnknown valueReference="1090304"/>
    <InitialUnknown valueReference="1090305"/>
    <InitialUnknown valueReference="1090306"/>
    <InitialUnknown valueReference="1090307"/>
    <InitialUnknown valueReference="1090308"/>
    <InitialUnknown valueReference="1091101"/>
    <InitialUnknown valueReference="1091102"/>
    <InitialUnknown valueReference="1091103"/>
    <InitialUnknown valueReference="1091104"/>
    <InitialUnknown valueReference="1091105"/>
    <InitialUnknown valueReference="1091106"/>
    <InitialUnknown valueReference="1091107"/>
    <InitialUnknown valueReference="1091108"/>
    <InitialUnknown valueReference="1091201"/>
    <InitialUnknown valueReference="1091202"/>
    <InitialUnknown valueReference="1091203"/>
    <InitialUnknown valueReference="1091204"/>
    <InitialUnknown valueReference="1091205"/>
    <InitialUnknown valueReference="1091206"/>
    <InitialUnknown valueReference="1091207"/>
    <InitialUnknown valueReference="1091208"/>
    <InitialUnknown valueReference="1100000"/>
    <InitialUnknown valueReference="1100101"/>
    <InitialUnknown valueReference="1100102"/>
    <InitialUnknown valueReference="1100201"/>
    <InitialUnknown valueReference="1100202"/>
    <InitialUnknown valueReference="1100301"/>
    <InitialUnknown valueReference="1100302"/>
    <InitialUnknown valueReference="1100303"/>
    <InitialUnknown valueReference="1100304"/>
    <InitialUnknown valueReference="1100305"/>
    <InitialUnknown valueReference="1100306"/>
    <InitialUnknown valueReference="1100307"/>
    <InitialUnknown valueReference="1100308"/>
    <InitialUnknown valueReference="1101101"/>
    <InitialUnknown valueReference="1101102"/>
    <InitialUnknown valueReference="1101103"/>
    <InitialUnknown valueReference="1101104"/>
    <InitialUnknown valueReference="1101105"/>
    <InitialUnknown valueReference="1101106"/>
    <InitialUnknown valueReference="1101107"/>
    <InitialUnknown valueReference="1101108"/>
    <InitialUnknown valueReference="1101201"/>
    <InitialUnknown valueReference="1101202"/>
    <InitialUnknown valueReference="1101203"/>
    <InitialUnknown valueReference="1101204"/>
    <InitialUnknown valueReference="1101205"/>
    <InitialUnknown valueReference="1101206"/>
    <InitialUnknown valueReference="1101207"/>
    <InitialUnknown valueReference="1101208"/>
    <InitialUnknown valueReference="1110000"/>
    <InitialUnknown valueReference="1110101"/>
    <InitialUnknown valueReference="1110102"/>
    <InitialUnknown valueReference="1110201"/>
    <InitialUnknown valueReference="1110202"/>
    <InitialUnknown valueReference="1110301"/>
    <InitialUnknown valueReference="1110302"/>
    <InitialUnknown valueReference="1110303"/>
    <InitialUnknown valueReference="1110304"/>
    <InitialUnknown valueReference="1110305"/>
    <InitialUnknown valueReference="1110306"/>
    <InitialUnknown valueReference="1110307"/>
    <InitialUnknown valueReference="1110308"/>
    <InitialUnknown valueReference="1111101"/>
    <InitialUnknown valueReference="1111102"/>
    <InitialUnknown valueReference="1111103"/>
    <InitialUnknown valueReference="1111104"/>
    <InitialUnknown valueReference="1111105"/>
    <InitialUnknown valueReference="1111106"/>
    <InitialUnknown valueReference="1111107"/>
    <InitialUnknown valueReference="1111108"/>
    <InitialUnknown valueReference="1111201"/>
    <InitialUnknown valueReference="1111202"/>
    <InitialUnknown valueReference="1111203"/>
    <InitialUnknown valueReference="1111204"/>
    <InitialUnknown valueReference="1111205"/>
    <InitialUnknown valueReference="1111206"/>
    <InitialUnknown valueReference="1111207"/>
    <InitialUnknown valueReference="1111208"/>
    <InitialUnknown valueReference="1120000"/>
    <InitialUnknown valueReference="1120101"/>
    <InitialUnknown valueReference="1120102"/>
    <InitialUnknown valueReference="1120201"/>
    <InitialUnknown valueReference="1120202"/>
    <InitialUnknown valueReference="1120301"/>
    <InitialUnknown valueReference="1120302"/>
    <InitialUnknown valueReference="1120303"/>
    <InitialUnknown valueReference="1120304"/>
    <InitialUnknown valueReference="1120305"/>
    <InitialUnknown valueReference="1120306"/>
    <InitialUnknown valueReference="1120307"/>
    <InitialUnknown valueReference="1120308"/>
    <InitialUnknown valueReference="1121101"/>
    <InitialUnknown valueReference="1121102"/>
    <InitialUnknown valueReference="1121103"/>
    <InitialUnknown valueReference="1121104"/>
    <InitialUnknown valueReference="1121105"/>
    <InitialUnknown valueReference="1121106"/>
    <InitialUnknown valueReference="1121107"/>
    <InitialUnknown valueReference="1121108"/>
    <InitialUnknown valueReference="1121201"/>
    <InitialUnknown valueReference="1121202"/>
    <InitialUnknown valueReference="1121203"/>
    <InitialUnknown valueReference="1121204"/>
    <InitialUnknown valueReference="1121205"/>
    <InitialUnknown valueReference="1121206"/>
    <InitialUnknown valueReference="1121207"/>
    <InitialUnknown valueReference="1121208"/>
    <InitialUnknown valueReference="1130000"/>
    <InitialUnknown valueReference="1130101"/>
    <InitialUnknown valueReference="1130102"/>
    <InitialUnknown valueReference="1130201"/>
    <InitialUnknown valueReference="1130202"/>
    <InitialUnknown valueReference="1130301"/>
    <InitialUnknown valueReference="1130302"/>
    <InitialUnknown valueReference="1130303"/>
    <InitialUnknown valueReference="1130304"/>
    <InitialUnknown valueReference="1130305"/>
    <InitialUnknown valueReference="1130306"/>
    <InitialUnknown valueReference="1130307"/>
    <InitialUnknown valueReference="1130308"/>
    <InitialUnknown valueReference="1131101"/>
    <InitialUnknown valueReference="1131102"/>
    <InitialUnknown valueReference="1131103"/>
    <InitialUnknown valueReference="1131104"/>
    <InitialUnknown valueReference="1131105"/>
    <InitialUnknown valueReference="1131106"/>
    <InitialUnknown valueReference="1131107"/>
    <InitialUnknown valueReference="1131108"/>
    <InitialUnknown valueReference="1131201"/>
    <InitialUnknown valueReference="1131202"/>
    <InitialUnknown valueReference="1131203"/>
    <InitialUnknown valueReference="1131204"/>
    <InitialUnknown valueReference="1131205"/>
    <InitialUnknown valueReference="1131206"/>
    <InitialUnknown valueReference="1131207"/>
    <InitialUnknown valueReference="1131208"/>
    <InitialUnknown valueReference="1140000"/>
    <InitialUnknown valueReference="1140101"/>
    <InitialUnknown valueReference="1140102"/>
    <InitialUnknown valueReference="1140201"/>
    <InitialUnknown valueReference="1140202"/>
    <InitialUnknown valueReference="1140301"/>
    <InitialUnknown valueReference="1140302"/>
    <InitialUnknown valueReference="1140303"/>
    <InitialUnknown valueReference="1140304"/>
    <InitialUnknown valueReference="1140305"/>
    <InitialUnknown valueReference="1140306"/>
    <InitialUnknown valueReference="1140307"/>
    <InitialUnknown valueReference="1140308"/>
    <InitialUnknown valueReference="1141101"/>
    <InitialUnknown valueReference="1141102"/>
    <InitialUnknown valueReference="1141103"/>
    <InitialUnknown valueReference="1141104"/>
    <InitialUnknown valueReference="1141105"/>
    <InitialUnknown valueReference="1141106"/>
    <InitialUnknown valueReference="1141107"/>
    <InitialUnknown valueReference="1141108"/>
    <InitialUnknown valueReference="1141201"/>
    <InitialUnknown valueReference="1141202"/>
    <InitialUnknown valueReference="1141203"/>
    <InitialUnknown valueReference="1141204"/>
    <InitialUnknown valueReference="1141205"/>
    <InitialUnknown valueReference="1141206"/>
    <InitialUnknown valueReference="1141207"/>
    <InitialUnknown valueReference="1141208"/>
    <InitialUnknown valueReference="1150000"/>
    <InitialUnknown valueReference="1150101"/>
    <InitialUnknown valueReference="1150102"/>
    <InitialUnknown valueReference="1150201"/>
    <InitialUnknown valueReference="1150202"/>
    <InitialUnknown valueReference="1150301"/>
    <InitialUnknown valueReference="1150302"/>
    <InitialUnknown valueReference="1150303"/>
    <InitialUnknown valueReference="1150304"/>
    <InitialUnknown valueReference="1150305"/>
    <InitialUnknown valueReference="1150306"/>
    <InitialUnknown valueReference="1150307"/>
    <InitialUnknown valueReference="1150308"/>
    <InitialUnknown valueReference="1151101"/>
    <InitialUnknown valueReference="1151102"/>
    <InitialUnknown valueReference="1151103"/>
    <InitialUnknown valueReference="1151104"/>
    <InitialUnknown valueReference="1151105"/>
    <InitialUnknown valueReference="1151106"/>
    <InitialUnknown valueReference="1151107"/>
    <InitialUnknown valueReference="1151108"/>
    <InitialUnknown valueReference="1151201"/>
    <InitialUnknown valueReference="1151202"/>
    <InitialUnknown valueReference="1151203"/>
    <InitialUnknown valueReference="1151204"/>
    <InitialUnknown valueReference="1151205"/>
    <InitialUnknown valueReference="1151206"/>
    <InitialUnknown valueReference="1151207"/>
    <InitialUnknown valueReference="1151208"/>
    <InitialUnknown valueReference="1160000"/>
    <InitialUnknown valueReference="1160101"/>
    <InitialUnknown valueReference="1160102"/>
    <InitialUnknown valueReference="1160201"/>
    <InitialUnknown valueReference="1160202"/>
    <InitialUnknown valueReference="1160301"/>
    <InitialUnknown valueReference="1160302"/>
    <InitialUnknown valueReference="1160303"/>
    <InitialUnknown valueReference="1160304"/>
    <InitialUnknown valueReference="1160305"/>
    <InitialUnknown valueReference="1160306"/>
    <InitialUnknown valueReference="1160307"/>
    <InitialUnknown valueReference="1160308"/>
    <InitialUnknown valueReference="1161101"/>
    <InitialUnknown valueReference="1161102"/>
    <InitialUnknown valueReference="1161103"/>
    <InitialUnknown valueReference="1161104"/>
    <InitialUnknown valueReference="1161105"/>
    <InitialUnknown valueReference="1161106"/>
    <InitialUnknown valueReference="1161107"/>
    <InitialUnknown valueReference="1161108"/>
    <InitialUnknown valueReference="1161201"/>
    <InitialUnknown valueReference="1161202"/>
    <InitialUnknown valueReference="1161203"/>
    <InitialUnknown valueReference="1161204"/>
    <InitialUnknown valueReference="1161205"/>
    <InitialUnknown valueReference="1161206"/>
    <InitialUnknown valueReference="1161207"/>
    <InitialUnknown valueReference="1161208"/>
    <InitialUnknown valueReference="1170000"/>
    <InitialUnknown valueReference="1170101"/>
    <InitialUnknown valueReference="1170102"/>
    <InitialUnknown valueReference="1170201"/>
    <InitialUnknown valueReference="1170202"/>
    <InitialUnknown valueReference="1170301"/>
    <InitialUnknown valueReference="1170302"/>
    <InitialUnknown valueReference="1170303"/>
    <InitialUnknown valueReference="1170304"/>
    <InitialUnknown valueReference="1170305"/>
    <InitialUnknown valueReference="1170306"/>
    <InitialUnknown valueReference="1170307"/>
    <InitialUnknown valueReference="1170308"/>
    <InitialUnknown valueReference="1171101"/>
    <InitialUnknown valueReference="1171102"/>
    <InitialUnknown valueReference="1171103"/>
    <InitialUnknown valueReference="1171104"/>
    <InitialUnknown valueReference="1171105"/>
    <InitialUnknown valueReference="1171106"/>
    <InitialUnknown valueReference="1171107"/>
    <InitialUnknown valueReference="1171108"/>
    <InitialUnknown valueReference="1171201"/>
    <InitialUnknown valueReference="1171202"/>
    <InitialUnknown valueReference="1171203"/>
    <InitialUnknown valueReference="1171204"/>
    <InitialUnknown valueReference="1171205"/>
    <InitialUnknown valueReference="1171206"/>
    <InitialUnknown valueReference="1171207"/>
    <InitialUnknown valueReference="1171208"/>
    <InitialUnknown valueReference="1180000"/>
    <InitialUnknown valueReference="1180101"/>
    <InitialUnknown valueReference="1180102"/>
    <InitialUnknown valueReference="1180201"/>
    <InitialUnknown valueReference="1180202"/>
    <InitialUnknown valueReference="1180301"/>
    <InitialUnknown valueReference="1180302"/>
    <InitialUnknown valueReference="1180303"/>
    <InitialUnknown valueReference="1180304"/>
    <InitialUnknown valueReference="1180305"/>
    <InitialUnknown valueReference="1180306"/>
    <InitialUnknown valueReference="1180307"/>
    <InitialUnknown valueReference="1180308"/>
    <InitialUnknown valueReference="1181101"/>
    <InitialUnknown valueReference="1181102"/>
    <InitialUnknown valueReference="1181103"/>
    <InitialUnknown valueReference="1181104"/>
    <InitialUnknown valueReference="1181105"/>
    <InitialUnknown valueReference="1181106"/>
    <InitialUnknown valueReference="1181107"/>
    <InitialUnknown valueReference="1181108"/>
    <InitialUnknown valueReference="1181201"/>
    <InitialUnknown valueReference="1181202"/>
    <InitialUnknown valueReference="1181203"/>
    <InitialUnknown valueReference="1181204"/>
    <InitialUnknown valueReference="1181205"/>
    <InitialUnknown valueReference="1181206"/>
    <InitialUnknown valueReference="1181207"/>
    <InitialUnknown valueReference="1181208"/>
    <InitialUnknown valueReference="1190000"/>
    <InitialUnknown valueReference="1190101"/>
    <InitialUnknown valueReference="1190102"/>
    <InitialUnknown valueReference="1190201"/>
    <InitialUnknown valueReference="1190202"/>
    <InitialUnknown valueReference="1190301"/>
    <InitialUnknown valueReference="1190302"/>
    <InitialUnknown valueReference="1190303"/>
    <InitialUnknown valueReference="1190304"/>
    <InitialUnknown valueReference="1190305"/>
    <InitialUnknown valueReference="1190306"/>
    <InitialUnknown valueReference="1190307"/>
    <InitialUnknown valueReference="1190308"/>
    <InitialUnknown valueReference="1191101"/>
    <InitialUnknown valueReference="1191102"/>
    <InitialUnknown valueReference="1191103"/>
    <InitialUnknown valueReference="1191104"/>
    <InitialUnknown valueReference="1191105"/>
    <InitialUnknown valueReference="1191106"/>
    <InitialUnknown valueReference="1191107"/>
    <InitialUnknown valueReference="1191108"/>
    <InitialUnknown valueReference="1191201"/>
    <InitialUnknown valueReference="1191202"/>
    <InitialUnknown valueReference="1191203"/>
    <InitialUnknown valueReference="1191204"/>
    <InitialUnknown valueReference="1191205"/>
    <InitialUnknown valueReference="1191206"/>
    <InitialUnknown valueReference="1191207"/>
    <InitialUnknown valueReference="1191208"/>
    <InitialUnknown valueReference="1200000"/>
    <InitialUnknown valueReference="1200101"/>
    <InitialUnknown valueReference="1200102"/>
    <InitialUnknown valueReference="1200201"/>
    <InitialUnknown valueReference="1200202"/>
    <InitialUnknown valueReference="1200301"/>
    <InitialUnknown valueReference="1200302"/>
    <InitialUnknown valueReference="1200303"/>
    <InitialUnknown valueReference="1200304"/>
    <InitialUnknown valueReference="1200305"/>
    <InitialUnknown valueReference="1200306"/>
    <InitialUnknown valueReference="1200307"/>
    <InitialUnknown valueReference="1200308"/>
    <InitialUnknown valueReference="1201101"/>
    <InitialUnknown valueReference="1201102"/>
    <InitialUnknown valueReference="1201103"/>
    <InitialUnknown valueReference="1201104"/>
    <InitialUnknown valueReference="1201105"/>
    <InitialUnknown valueReference="1201106"/>
    <InitialUnknown valueReference="1201107"/>
    <InitialUnknown valueReference="1201108"/>
    <InitialUnknown valueReference="1201201"/>
    <InitialUnknown valueReference="1201202"/>
    <InitialUnknown valueReference="1201203"/>
    <InitialUnknown valueReference="1201204"/>
    <InitialUnknown valueReference="1201205"/>
    <InitialUnknown valueReference="1201206"/>
    <InitialUnknown valueReference="1201207"/>
    <InitialUnknown valueReference="1201208"/>
    <InitialUnknown valueReference="1210000"/>
    <InitialUnknown valueReference="1210101"/>
    <InitialUnknown valueReference="1210102"/>
    <InitialUnknown valueReference="1210201"/>
    <InitialUnknown valueReference="1210202"/>
    <InitialUnknown valueReference="1210301"/>
    <InitialUnknown valueReference="1210302"/>
    <InitialUnknown valueReference="1210303"/>
    <InitialUnknown valueReference="1210304"/>
    <InitialUnknown valueReference="1210305"/>
    <InitialUnknown valueReference="1210306"/>
    <InitialUnknown valueReference="1210307"/>
    <InitialUnknown valueReference="1210308"/>
    <InitialUnknown valueReference="1211101"/>
    <InitialUnknown valueReference="1211102"/>
    <InitialUnknown valueReference="1211103"/>
    <InitialUnknown valueReference="1211104"/>
    <InitialUnknown valueReference="1211105"/>
    <InitialUnknown valueReference="1211106"/>
    <InitialUnknown valueReference="1211107"/>
    <InitialUnknown valueReference="1211108"/>
    <InitialUnknown valueReference="1211201"/>
    <InitialUnknown valueReference="1211202"/>
    <InitialUnknown valueReference="1211203"/>
    <InitialUnknown valueReference="1211204"/>
    <InitialUnknown valueReference="1211205"/>
    <InitialUnknown valueReference="1211206"/>
    <InitialUnknown valueReference="1211207"/>
    <InitialUnknown valueReference="1211208"/>
    <InitialUnknown valueReference="1220000"/>
    <InitialUnknown valueReference="1220101"/>
    <InitialUnknown valueReference="1220102"/>
    <InitialUnknown valueReference="1220201"/>
    <InitialUnknown valueReference="1220202"/>
    <InitialUnknown valueReference="1220301"/>
    <InitialUnknown valueReference="1220302"/>
    <InitialUnknown valueReference="1220303"/>
    <InitialUnknown valueReference="1220304"/>
    <InitialUnknown valueReference="1220305"/>
    <InitialUnknown valueReference="1220306"/>
    <InitialUnknown valueReference="1220307"/>
    <InitialUnknown valueReference="1220308"/>
    <InitialUnknown valueReference="1221101"/>
    <InitialUnknown valueReference="1221102"/>
    <InitialUnknown valueReference="1221103"/>
    <InitialUnknown valueReference="1221104"/>
    <InitialUnknown valueReference="1221105"/>
    <InitialUnknown valueReference="1221106"/>
    <InitialUnknown valueReference="1221107"/>
    <InitialUnknown valueReference="1221108"/>
    <InitialUnknown valueReference="1221201"/>
    <InitialUnknown valueReference="1221202"/>
    <InitialUnknown valueReference="1221203"/>
    <InitialUnknown valueReference="1221204"/>
    <InitialUnknown valueReference="1221205"/>
    <InitialUnknown valueReference="1221206"/>
    <InitialUnknown valueReference="1221207"/>
    <InitialUnknown valueReference="1221208"/>
    <InitialUnknown valueReference="1230000"/>
    <InitialUnknown valueReference="1230101"/>
    <InitialUnknown valueReference="1230102"/>
    <InitialUnknown valueReference="1230201"/>
    <InitialUnknown valueReference="1230202"/>
    <InitialUnknown valueReference="1230301"/>
    <InitialUnknown valueReference="1230302"/>
    <InitialUnknown valueReference="1230303"/>
    <InitialUnknown valueReference="1230304"/>
    <InitialUnknown valueReference="1230305"/>
    <InitialUnknown valueReference="1230306"/>
    <InitialUnknown valueReference="1230307"/>
    <InitialUnknown valueReference="1230308"/>
    <InitialUnknown valueReference="1231101"/>
    <InitialUnknown valueReference="1231102"/>
    <InitialUnknown valueReference="1231103"/>
    <InitialUnknown valueReference="1231104"/>
    <InitialUnknown valueReference="1231105"/>
    <InitialUnknown valueReference="1231106"/>
    <InitialUnknown valueReference="1231107"/>
    <InitialUnknown valueReference="1231108"/>
    <InitialUnknown valueReference="1231201"/>
    <InitialUnknown valueReference="1231202"/>
    <InitialUnknown valueReference="1231203"/>
    <InitialUnknown valueReference="1231204"/>
    <InitialUnknown valueReference="1231205"/>
    <InitialUnknown valueReference="1231206"/>
    <InitialUnknown valueReference="1231207"/>
    <InitialUnknown valueReference="1231208"/>
    <InitialUnknown valueReference="1240000"/>
    <InitialUnknown valueReference="1240101"/>
    <InitialUnknown valueReference="1240102"/>
    <InitialUnknown valueReference="1240201"/>
    <InitialUnknown valueReference="1240202"/>
    <InitialUnknown valueReference="1240301"/>
    <InitialUnknown valueReference="1240302"/>
    <InitialUnknown valueReference="1240303"/>
    <InitialUnknown valueReference="1240304"/>
    <InitialUnknown valueReference="1240305"/>
    <InitialUnknown valueReference="1240306"/>
    <InitialUnknown valueReference="1240307"/>
    <InitialUnknown valueReference="1240308"/>
    <InitialUnknown valueReference="1241101"/>
    <InitialUnknown valueReference="1241102"/>
    <InitialUnknown valueReference="1241103"/>
    <InitialUnknown valueReference="1241104"/>
    <InitialUnknown valueReference="1241105"/>
    <InitialUnknown valueReference="1241106"/>
    <InitialUnknown valueReference="1241107"/>
    <InitialUnknown valueReference="1241108"/>
    <InitialUnknown valueReference="1241201"/>
    <InitialUnknown valueReference="1241202"/>
    <InitialUnknown valueReference="1241203"/>
    <InitialUnknown valueReference="1241204"/>
    <InitialUnknown valueReference="1241205"/>
    <InitialUnknown valueReference="1241206"/>
    <InitialUnknown valueReference="1241207"/>
    <InitialUnknown valueReference="1241208"/>
    <InitialUnknown valueReference="1250000"/>
    <InitialUnknown valueReference="1250101"/>
    <InitialUnknown valueReference="1250102"/>
    <InitialUnknown valueReference="1250201"/>
    <InitialUnknown valueReference="1250202"/>
    <InitialUnknown valueReference="1250301"/>
    <InitialUnknown valueReference="1250302"/>
    <InitialUnknown valueReference="1250303"/>
    <InitialUnknown valueReference="1250304"/>
    <InitialUnknown valueReference="1250305"/>
    <InitialUnknown valueReference="1250306"/>
    <InitialUnknown valueReference="1250307"/>
    <InitialUnknown valueReference="1250308"/>
    <InitialUnknown valueReference="1251101"/>
    <InitialUnknown valueReference="1251102"/>
    <InitialUnknown valueReference="1251103"/>
    <InitialUnknown valueReference="1251104"/>
    <InitialUnknown valueReference="1251105"/>
    <InitialUnknown valueReference="1251106"/>
    <InitialUnknown valueReference="1251107"/>
    <InitialUnknown valueReference="1251108"/>
    <InitialUnknown valueReference="1251201"/>
    <InitialUnknown valueReference="1251202"/>
    <InitialUnknown valueReference="1251203"/>
    <InitialUnknown valueReference="1251204"/>
    <InitialUnknown valueReference="1251205"/>
    <InitialUnknown valueReference="1251206"/>
    <InitialUnknown valueReference="1251207"/>
    <InitialUnknown valueReference="1251208"/>
    <InitialUnknown valueReference="1260000"/>
    <InitialUnknown valueReference="1260101"/>
    <InitialUnknown valueReference="1260102"/>
    <InitialUnknown valueReference="1260201"/>
    <InitialUnknown valueReference="1260202"/>
    <InitialUnknown valueReference="1260301"/>
    <InitialUnknown valueReference="1260302"/>
    <InitialUnknown valueReference="1260303"/>
    <InitialUnknown valueReference="1260304"/>
    <InitialUnknown valueReference="1260305"/>
    <InitialUnknown valueReference="1260306"/>
    <InitialUnknown valueReference="1260307"/>
    <InitialUnknown valueReference="1260308"/>
    <InitialUnknown valueReference="1261101"/>
    <InitialUnknown valueReference="1261102"/>
    <InitialUnknown valueReference="1261103"/>
    <InitialUnknown valueReference="1261104"/>
    <InitialUnknown valueReference="1261105"/>
    <InitialUnknown valueReference="1261106"/>
    <InitialUnknown valueReference="1261107"/>
    <InitialUnknown valueReference="1261108"/>
    <InitialUnknown valueReference="1261201"/>
    <InitialUnknown valueReference="1261202"/>
    <InitialUnknown valueReference="1261203"/>
    <InitialUnknown valueReference="1261204"/>
    <InitialUnknown valueReference="1261205"/>
    <InitialUnknown valueReference="1261206"/>
    <InitialUnknown valueReference="1261207"/>
    <InitialUnknown valueReference="1261208"/>
    <InitialUnknown valueReference="1270000"/>
    <InitialUnknown valueReference="1270101"/>
    <InitialUnknown valueReference="1270102"/>
    <InitialUnknown valueReference="1270201"/>
    <InitialUnknown valueReference="1270202"/>
    <InitialUnknown valueReference="1270301"/>
    <InitialUnknown valueReference="1270302"/>
    <InitialUnknown valueReference="1270303"/>
    <InitialUnknown valueReference="1270304"/>
    <InitialUnknown valueReference="1270305"/>
    <InitialUnknown valueReference="1270306"/>
    <InitialUnknown valueReference="1270307"/>
    <InitialUnknown valueReference="1270308"/>
    <InitialUnknown valueReference="1271101"/>
    <InitialUnknown valueReference="1271102"/>
    <InitialUnknown valueReference="1271103"/>
    <InitialUnknown valueReference="1271104"/>
    <InitialUnknown valueReference="1271105"/>
    <InitialUnknown valueReference="1271106"/>
    <InitialUnknown valueReference="1271107"/>
    <InitialUnknown valueReference="1271108"/>
    <InitialUnknown valueReference="1271201"/>
    <InitialUnknown valueReference="1271202"/>
    <InitialUnknown valueReference="1271203"/>
    <InitialUnknown valueReference="1271204"/>
    <InitialUnknown valueReference="1271205"/>
    <InitialUnknown valueReference="1271206"/>
    <InitialUnknown valueReference="1271207"/>
    <InitialUnknown valueReference="1271208"/>
    <InitialUnknown valueReference="1280000"/>
    <InitialUnknown valueReference="1280101"/>
    <InitialUnknown valueReference="1280102"/>
    <InitialUnknown valueReference="1280201"/>
    <InitialUnknown valueReference="1280202"/>
    <InitialUnknown valueReference="1280301"/>
    <InitialUnknown valueReference="1280302"/>
    <InitialUnknown valueReference="1280303"/>
    <InitialUnknown valueReference="1280304"/>
    <InitialUnknown valueReference="1280305"/>
    <InitialUnknown valueReference="1280306"/>
    <InitialUnknown valueReference="1280307"/>
    <InitialUnknown valueReference="1280308"/>
    <InitialUnknown valueReference="1281101"/>
    <InitialUnknown valueReference="1281102"/>
    <InitialUnknown valueReference="1281103"/>
    <InitialUnknown valueReference="1281104"/>
    <InitialUnknown valueReference="1281105"/>
    <InitialUnknown valueReference="1281106"/>
    <InitialUnknown valueReference="1281107"/>
    <InitialUnknown valueReference="1281108"/>
    <InitialUnknown valueReference="1281201"/>
    <InitialUnknown valueReference="1281202"/>
    <InitialUnknown valueReference="1281203"/>
    <InitialUnknown valueReference="1281204"/>
    <InitialUnknown valueReference="1281205"/>
    <InitialUnknown valueReference="1281206"/>
    <InitialUnknown valueReference="1281207"/>
    <InitialUnknown valueReference="1281208"/>
    <InitialUnknown valueReference="1290000"/>
    <InitialUnknown valueReference="1290101"/>
    <InitialUnknown valueReference="1290102"/>
    <InitialUnknown valueReference="1290201"/>
    <InitialUnknown valueReference="1290202"/>
    <InitialUnknown valueReference="1290301"/>
    <InitialUnknown valueReference="1290302"/>
    <InitialUnknown valueReference="1290303"/>
    <InitialUnknown valueReference="1290304"/>
    <InitialUnknown valueReference="1290305"/>
    <InitialUnknown valueReference="1290306"/>
    <InitialUnknown valueReference="1290307"/>
    <InitialUnknown valueReference="1290308"/>
    <InitialUnknown valueReference="1291101"/>
    <InitialUnknown valueReference="1291102"/>
    <InitialUnknown valueReference="1291103"/>
    <InitialUnknown valueReference="1291104"/>
    <InitialUnknown valueReference="1291105"/>
    <InitialUnknown valueReference="1291106"/>
    <InitialUnknown valueReference="1291107"/>
    <InitialUnknown valueReference="1291108"/>
    <InitialUnknown valueReference="1291201"/>
    <InitialUnknown valueReference="1291202"/>
    <InitialUnknown valueReference="1291203"/>
    <InitialUnknown valueReference="1291204"/>
    <InitialUnknown valueReference="1291205"/>
    <InitialUnknown valueReference="1291206"/>
    <InitialUnknown valueReference="1291207"/>
    <InitialUnknown valueReference="1291208"/>
    <InitialUnknown valueReference="1300000"/>
    <InitialUnknown valueReference="1300101"/>
    <InitialUnknown valueReference="1300102"/>
    <InitialUnknown valueReference="1300201"/>
    <InitialUnknown valueReference="1300202"/>
    <InitialUnknown valueReference="1300301"/>
    <InitialUnknown valueReference="1300302"/>
    <InitialUnknown valueReference="1300303"/>
    <InitialUnknown valueReference="1300304"/>
    <InitialUnknown valueReference="1300305"/>
    <InitialUnknown valueReference="1300306"/>
    <InitialUnknown valueReference="1300307"/>
    <InitialUnknown valueReference="1300308"/>
    <InitialUnknown valueReference="1301101"/>
    <InitialUnknown valueReference="1301102"/>
    <InitialUnknown valueReference="1301103"/>
    <InitialUnknown valueReference="1301104"/>
    <InitialUnknown valueReference="1301105"/>
    <InitialUnknown valueReference="1301106"/>
    <InitialUnknown valueReference="1301107"/>
    <InitialUnknown valueReference="1301108"/>
    <InitialUnknown valueReference="1301201"/>
    <InitialUnknown valueReference="1301202"/>
    <InitialUnknown valueReference="1301203"/>
    <InitialUnknown valueReference="1301204"/>
    <InitialUnknown valueReference="1301205"/>
    <InitialUnknown valueReference="1301206"/>
    <InitialUnknown valueReference="1301207"/>
    <InitialUnknown valueReference="1301208"/>
    <InitialUnknown valueReference="1310000"/>
    <InitialUnknown valueReference="1310101"/>
    <InitialUnknown valueReference="1310102"/>
    <InitialUnknown valueReference="1310201"/>
    <InitialUnknown valueReference="1310202"/>
    <InitialUnknown valueReference="1310301"/>
    <InitialUnknown valueReference="1310302"/>
    <InitialUnknown valueReference="1310303"/>
    <InitialUnknown valueReference="1310304"/>
    <InitialUnknown valueReference="1310305"/>
    <InitialUnknown valueReference="1310306"/>
    <InitialUnknown valueReference="1310307"/>
    <InitialUnknown valueReference="1310308"/>
    <InitialUnknown valueReference="1311101"/>
    <InitialUnknown valueReference="1311102"/>
    <InitialUnknown valueReference="1311103"/>
    <InitialUnknown valueReference="1311104"/>
    <InitialUnknown valueReference="1311105"/>
    <InitialUnknown valueReference="1311106"/>
    <InitialUnknown valueReference="1311107"/>
    <InitialUnknown valueReference="1311108"/>
    <InitialUnknown valueReference="1311201"/>
    <InitialUnknown valueReference="1311202"/>
    <InitialUnknown valueReference="1311203"/>
    <InitialUnknown valueReference="1311204"/>
    <InitialUnknown valueReference="1311205"/>
    <InitialUnknown valueReference="1311206"/>
    <InitialUnknown valueReference="1311207"/>
    <InitialUnknown valueReference="1311208"/>
    <InitialUnknown valueReference="1320000"/>
    <InitialUnknown valueReference="1320101"/>
    <InitialUnknown valueReference="1320102"/>
    <InitialUnknown valueReference="1320201"/>
    <InitialUnknown valueReference="1320202"/>
    <InitialUnknown valueReference="1320301"/>
    <InitialUnknown valueReference="1320302"/>
    <InitialUnknown valueReference="1320303"/>
    <InitialUnknown valueReference="1320304"/>
    <InitialUnknown valueReference="1320305"/>
    <InitialUnknown valueReference="1320306"/>
    <InitialUnknown valueReference="1320307"/>
    <InitialUnknown valueReference="1320308"/>
    <InitialUnknown valueReference="1321101"/>
    <InitialUnknown valueReference="1321102"/>
    <InitialUnknown valueReference="1321103"/>
    <InitialUnknown valueReference="1321104"/>
    <InitialUnknown valueReference="1321105"/>
    <InitialUnknown valueReference="1321106"/>
    <InitialUnknown valueReference="1321107"/>
    <InitialUnknown valueReference="1321108"/>
    <InitialUnknown valueReference="1321201"/>
    <InitialUnknown valueReference="1321202"/>
    <InitialUnknown valueReference="1321203"/>
    <InitialUnknown valueReference="1321204"/>
    <InitialUnknown valueReference="1321205"/>
    <InitialUnknown valueReference="1321206"/>
    <InitialUnknown valueReference="1321207"/>
    <InitialUnknown valueReference="1321208"/>
    <InitialUnknown valueReference="1330000"/>
    <InitialUnknown valueReference="1330101"/>
    <InitialUnknown valueReference="1330102"/>
    <InitialUnknown valueReference="1330201"/>
    <InitialUnknown valueReference="1330202"/>
    <InitialUnknown valueReference="1330301"/>
    <InitialUnknown valueReference="1330302"/>
    <InitialUnknown valueReference="1330303"/>
    <InitialUnknown valueReference="1330304"/>
    <InitialUnknown valueReference="1330305"/>
    <InitialUnknown valueReference="1330306"/>
    <InitialUnknown valueReference="1330307"/>
    <InitialUnknown valueReference="1330308"/>
    <InitialUnknown valueReference="1331101"/>
    <InitialUnknown valueReference="1331102"/>
    <InitialUnknown valueReference="1331103"/>
    <InitialUnknown valueReference="1331104"/>
    <InitialUnknown valueReference="1331105"/>
    <InitialUnknown valueReference="1331106"/>
    <InitialUnknown valueReference="1331107"/>
    <InitialUnknown valueReference="1331108"/>
    <InitialUnknown valueReference="1331201"/>
    <InitialUnknown valueReference="1331202"/>
    <InitialUnknown valueReference="1331203"/>
    <InitialUnknown valueReference="1331204"/>
    <InitialUnknown valueReference="1331205"/>
    <InitialUnknown valueReference="1331206"/>
    <InitialUnknown valueReference="1331207"/>
    <InitialUnknown valueReference="1331208"/>
    <InitialUnknown valueReference="1340000"/>
    <InitialUnknown valueReference="1340101"/>
    <InitialUnknown valueReference="1340102"/>
    <InitialUnknown valueReference="1340201"/>
    <InitialUnknown valueReference="1340202"/>
    <InitialUnknown valueReference="1340301"/>
    <InitialUnknown valueReference="1340302"/>
    <InitialUnknown valueReference="1340303"/>
    <InitialUnknown valueReference="1340304"/>
    <InitialUnknown valueReference="1340305"/>
    <InitialUnknown valueReference="1340306"/>
    <InitialUnknown valueReference="1340307"/>
    <InitialUnknown valueReference="1340308"/>
    <InitialUnknown valueReference="1341101"/>
    <InitialUnknown valueReference="1341102"/>
    <InitialUnknown valueReference="1341103"/>
    <InitialUnknown valueReference="1341104"/>
    <InitialUnknown valueReference="1341105"/>
    <InitialUnknown valueReference="1341106"/>
    <InitialUnknown valueReference="1341107"/>
    <InitialUnknown valueReference="1341108"/>
    <InitialUnknown valueReference="1341201"/>
    <InitialUnknown valueReference="1341202"/>
    <InitialUnknown valueReference="1341203"/>
    <InitialUnknown valueReference="1341204"/>
    <InitialUnknown valueReference="1341205"/>
    <InitialUnknown valueReference="1341206"/>
    <InitialUnknown valueReference="1341207"/>
    <InitialUnknown valueReference="1341208"/>
    <InitialUnknown valueReference="1350000"/>
    <InitialUnknown valueReference="1350101"/>
    <InitialUnknown valueReference="1350102"/>
    <InitialUnknown valueReference="1350201"/>
    <InitialUnknown valueReference="1350202"/>
    <InitialUnknown valueReference="1350301"/>
    <InitialUnknown valueReference="1350302"/>
    <InitialUnknown valueReference="1350303"/>
    <InitialUnknown valueReference="1350304"/>
    <InitialUnknown valueReference="1350305"/>
    <InitialUnknown valueReference="1350306"/>
    <InitialUnknown valueReference="1350307"/>
    <InitialUnknown valueReference="1350308"/>
    <InitialUnknown valueReference="1351101"/>
    <InitialUnknown valueReference="1351102"/>
    <InitialUnknown valueReference="1351103"/>
    <InitialUnknown valueReference="1351104"/>
    <InitialUnknown valueReference="1351105"/>
    <InitialUnknown valueReference="1351106"/>
    <InitialUnknown valueReference="1351107"/>
    <InitialUnknown valueReference="1351108"/>
    <InitialUnknown valueReference="1351201"/>
    <InitialUnknown valueReference="1351202"/>
    <InitialUnknown valueReference="1351203"/>
    <InitialUnknown valueReference="1351204"/>
    <InitialUnknown valueReference="1351205"/>
    <InitialUnknown valueReference="1351206"/>
    <InitialUnknown valueReference="1351207"/>
    <InitialUnknown valueReference="1351208"/>
    <InitialUnknown valueReference="1360000"/>
    <InitialUnknown valueReference="1360101"/>
    <InitialUnknown valueReference="1360102"/>
    <InitialUnknown valueReference="1360201"/>
    <InitialUnknown valueReference="1360202"/>
    <InitialUnknown valueReference="1360301"/>
    <InitialUnknown valueReference="1360302"/>
    <InitialUnknown valueReference="1360303"/>
    <InitialUnknown valueReference="1360304"/>
    <InitialUnknown valueReference="1360305"/>
    <InitialUnknown valueReference="1360306"/>
    <InitialUnknown valueReference="1360307"/>
    <InitialUnknown valueReference="1360308"/>
    <InitialUnknown valueReference="1361101"/>
    <InitialUnknown valueReference="1361102"/>
    <InitialUnknown valueReference="1361103"/>
    <InitialUnknown valueReference="1361104"/>
    <InitialUnknown valueReference="1361105"/>
    <InitialUnknown valueReference="1361106"/>
    <InitialUnknown valueReference="1361107"/>
    <InitialUnknown valueReference="1361108"/>
    <InitialUnknown valueReference="1361201"/>
    <InitialUnknown valueReference="1361202"/>
    <InitialUnknown valueReference="1361203"/>
    <InitialUnknown valueReference="1361204"/>
    <InitialUnknown valueReference="1361205"/>
    <InitialUnknown valueReference="1361206"/>
    <InitialUnknown valueReference="1361207"/>
    <InitialUnknown valueReference="1361208"/>
    <InitialUnknown valueReference="1370000"/>
    <InitialUnknown valueReference="1370101"/>
    <InitialUnknown valueReference="1370102"/>
    <InitialUnknown valueReference="1370201"/>
    <InitialUnknown valueReference="1370202"/>
    <InitialUnknown valueReference="1370301"/>
    <InitialUnknown valueReference="1370302"/>
    <InitialUnknown valueReference="1370303"/>
    <InitialUnknown valueReference="1370304"/>
    <InitialUnknown valueReference="1370305"/>
    <InitialUnknown valueReference="1370306"/>
    <InitialUnknown valueReference="1370307"/>
    <InitialUnknown valueReference="1370308"/>
    <InitialUnknown valueReference="1371101"/>
    <InitialUnknown valueReference="1371102"/>
    <InitialUnknown valueReference="1371103"/>
    <InitialUnknown valueReference="1371104"/>
    <InitialUnknown valueReference="1371105"/>
    <InitialUnknown valueReference="1371106"/>
    <InitialUnknown valueReference="1371107"/>
    <InitialUnknown valueReference="1371108"/>
    <InitialUnknown valueReference="1371201"/>
    <InitialUnknown valueReference="1371202"/>
    <InitialUnknown valueReference="1371203"/>
    <InitialUnknown valueReference="1371204"/>
    <InitialUnknown valueReference="1371205"/>
    <InitialUnknown valueReference="1371206"/>
    <InitialUnknown valueReference="1371207"/>
    <InitialUnknown valueReference="1371208"/>
    <InitialUnknown valueReference="1380000"/>
    <InitialUnknown valueReference="1380101"/>
    <InitialUnknown valueReference="1380102"/>
    <InitialUnknown valueReference="1380201"/>
    <InitialUnknown valueReference="1380202"/>
    <InitialUnknown valueReference="1380301"/>
    <InitialUnknown valueReference="1380302"/>
    <InitialUnknown valueReference="1380303"/>
    <InitialUnknown valueReference="1380304"/>
    <InitialUnknown valueReference="1380305"/>
    <InitialUnknown valueReference="1380306"/>
    <InitialUnknown valueReference="1380307"/>
    <InitialUnknown valueReference="1380308"/>
    <InitialUnknown valueReference="1381101"/>
    <InitialUnknown valueReference="1381102"/>
    <InitialUnknown valueReference="1381103"/>
    <InitialUnknown valueReference="1381104"/>
    <InitialUnknown valueReference="1381105"/>
    <InitialUnknown valueReference="1381106"/>
    <InitialUnknown valueReference="1381107"/>
    <InitialUnknown valueReference="1381108"/>
    <InitialUnknown valueReference="1381201"/>
    <InitialUnknown valueReference="1381202"/>
    <InitialUnknown valueReference="1381203"/>
    <InitialUnknown valueReference="1381204"/>
    <InitialUnknown valueReference="1381205"/>
    <InitialUnknown valueReference="1381206"/>
    <InitialUnknown valueReference="1381207"/>
    <InitialUnknown valueReference="1381208"/>
    <InitialUnknown valueReference="1390000"/>
    <InitialUnknown valueReference="1390101"/>
    <InitialUnknown valueReference="1390102"/>
    <InitialUnknown valueReference="1390201"/>
    <InitialUnknown valueReference="1390202"/>
    <InitialUnknown valueReference="1390301"/>
    <InitialUnknown valueReference="1390302"/>
    <InitialUnknown valueReference="1390303"/>
    <InitialUnknown valueReference="1390304"/>
    <InitialUnknown valueReference="1390305"/>
    <InitialUnknown valueReference="1390306"/>
    <InitialUnknown valueReference="1390307"/>
    <InitialUnknown valueReference="1390308"/>
    <InitialUnknown valueReference="1391101"/>
    <InitialUnknown valueReference="1391102"/>
    <InitialUnknown valueReference="1391103"/>
    <InitialUnknown valueReference="1391104"/>
    <InitialUnknown valueReference="1391105"/>
    <InitialUnknown valueReference="1391106"/>
    <InitialUnknown valueReference="1391107"/>
    <InitialUnknown valueReference="1391108"/>
    <InitialUnknown valueReference="1391201"/>
    <InitialUnknown valueReference="1391202"/>
    <InitialUnknown valueReference="1391203"/>
    <InitialUnknown valueReference="1391204"/>
    <InitialUnknown valueReference="1391205"/>
    <InitialUnknown valueReference="1391206"/>
    <InitialUnknown valueReference="1391207"/>
    <InitialUnknown valueReference="1391208"/>
    <InitialUnknown valueReference="1400000"/>
    <InitialUnknown valueReference="1400101"/>
    <InitialUnknown valueReference="1400102"/>
    <InitialUnknown valueReference="1400201"/>
    <InitialUnknown valueReference="1400202"/>
    <InitialUnknown valueReference="1400301"/>
    <InitialUnknown valueReference="1400302"/>
    <InitialUnknown valueReference="1400303"/>
    <InitialUnknown valueReference="1400304"/>
    <InitialUnknown valueReference="1400305"/>
    <InitialUnknown valueReference="1400306"/>
    <InitialUnknown valueReference="1400307"/>
    <InitialUnknown valueReference="1400308"/>
    <InitialUnknown valueReference="1401101"/>
    <InitialUnknown valueReference="1401102"/>
    <InitialUnknown valueReference="1401103"/>
    <InitialUnknown valueReference="1401104"/>
    <InitialUnknown valueReference="1401105"/>
    <InitialUnknown valueReference="1401106"/>
    <InitialUnknown valueReference="1401107"/>
    <InitialUnknown valueReference="1401108"/>
    <InitialUnknown valueReference="1401201"/>
    <InitialUnknown valueReference="1401202"/>
    <InitialUnknown valueReference="1401203"/>
    <InitialUnknown valueReference="1401204"/>
    <InitialUnknown valueReference="1401205"/>
    <InitialUnknown valueReference="1401206"/>
    <InitialUnknown valueReference="1401207"/>
    <InitialUnknown valueReference="1401208"/>
    <InitialUnknown valueReference="1410000"/>
    <InitialUnknown valueReference="1410101"/>
    <InitialUnknown valueReference="1410102"/>
    <InitialUnknown valueReference="1410201"/>
    <InitialUnknown valueReference="1410202"/>
    <InitialUnknown valueReference="1410301"/>
    <InitialUnknown valueReference="1410302"/>
    <InitialUnknown valueReference="1410303"/>
    <InitialUnknown valueReference="1410304"/>
    <InitialUnknown valueReference="1410305"/>
    <InitialUnknown valueReference="1410306"/>
    <InitialUnknown valueReference="1410307"/>
    <InitialUnknown valueReference="1410308"/>
    <InitialUnknown valueReference="1411101"/>
    <InitialUnknown valueReference="1411102"/>
    <InitialUnknown valueReference="1411103"/>
    <InitialUnknown valueReference="1411104"/>
    <InitialUnknown valueReference="1411105"/>
    <InitialUnknown valueReference="1411106"/>
    <InitialUnknown valueReference="1411107"/>
    <InitialUnknown valueReference="1411108"/>
    <InitialUnknown valueReference="1411201"/>
    <InitialUnknown valueReference="1411202"/>
    <InitialUnknown valueReference="1411203"/>
    <InitialUnknown valueReference="1411204"/>
    <InitialUnknown valueReference="1411205"/>
    <InitialUnknown valueReference="1411206"/>
    <InitialUnknown valueReference="1411207"/>
    <InitialUnknown valueReference="1411208"/>
    <InitialUnknown valueReference="1420000"/>
    <InitialUnknown valueReference="1420101"/>
    <InitialUnknown valueReference="1420102"/>
    <InitialUnknown valueReference="1420201"/>
    <InitialUnknown valueReference="1420202"/>
    <InitialUnknown valueReference="1420301"/>
    <InitialUnknown valueReference="1420302"/>
    <InitialUnknown valueReference="1420303"/>
    <InitialUnknown valueReference="1420304"/>
    <InitialUnknown valueReference="1420305"/>
    <InitialUnknown valueReference="1420306"/>
    <InitialUnknown valueReference="1420307"/>
    <InitialUnknown valueReference="1420308"/>
    <InitialUnknown valueReference="1421101"/>
    <InitialUnknown valueReference="1421102"/>
    <InitialUnknown valueReference="1421103"/>
    <InitialUnknown valueReference="1421104"/>
    <InitialUnknown valueReference="1421105"/>
    <InitialUnknown valueReference="1421106"/>
    <InitialUnknown valueReference="1421107"/>
    <InitialUnknown valueReference="1421108"/>
    <InitialUnknown valueReference="1421201"/>
    <InitialUnknown valueReference="1421202"/>
    <InitialUnknown valueReference="1421203"/>
    <InitialUnknown valueReference="1421204"/>
    <InitialUnknown valueReference="1421205"/>
    <InitialUnknown valueReference="1421206"/>
    <InitialUnknown valueReference="1421207"/>
    <InitialUnknown valueReference="1421208"/>
    <InitialUnknown valueReference="1430000"/>
    <InitialUnknown valueReference="1430101"/>
    <InitialUnknown valueReference="1430102"/>
    <InitialUnknown valueReference="1430201"/>
    <InitialUnknown valueReference="1430202"/>
    <InitialUnknown valueReference="1430301"/>
    <InitialUnknown valueReference="1430302"/>
    <InitialUnknown valueReference="1430303"/>
    <InitialUnknown valueReference="1430304"/>
    <InitialUnknown valueReference="1430305"/>
    <InitialUnknown valueReference="1430306"/>
    <InitialUnknown valueReference="1430307"/>
    <InitialUnknown valueReference="1430308"/>
    <InitialUnknown valueReference="1431101"/>
    <InitialUnknown valueReference="1431102"/>
    <InitialUnknown valueReference="1431103"/>
    <InitialUnknown valueReference="1431104"/>
    <InitialUnknown valueReference="1431105"/>
    <InitialUnknown valueReference="1431106"/>
    <InitialUnknown valueReference="1431107"/>
    <InitialUnknown valueReference="1431108"/>
    <InitialUnknown valueReference="1431201"/>
    <InitialUnknown valueReference="1431202"/>
    <InitialUnknown valueReference="1431203"/>
    <InitialUnknown valueReference="1431204"/>
    <InitialUnknown valueReference="1431205"/>
    <InitialUnknown valueReference="1431206"/>
    <InitialUnknown valueReference="1431207"/>
    <InitialUnknown valueReference="1431208"/>
    <InitialUnknown valueReference="1440000"/>
    <InitialUnknown valueReference="1440101"/>
    <InitialUnknown valueReference="1440102"/>
    <InitialUnknown valueReference="1440201"/>
    <InitialUnknown valueReference="1440202"/>
    <InitialUnknown valueReference="1440301"/>
    <InitialUnknown valueReference="1440302"/>
    <InitialUnknown valueReference="1440303"/>
    <InitialUnknown valueReference="1440304"/>
    <InitialUnknown valueReference="1440305"/>
    <InitialUnknown valueReference="1440306"/>
    <InitialUnknown valueReference="1440307"/>
    <InitialUnknown valueReference="1440308"/>
    <InitialUnknown valueReference="1441101"/>
    <InitialUnknown valueReference="1441102"/>
    <InitialUnknown valueReference="1441103"/>
    <InitialUnknown valueReference="1441104"/>
    <InitialUnknown valueReference="1441105"/>
    <InitialUnknown valueReference="1441106"/>
    <InitialUnknown valueReference="1441107"/>
    <InitialUnknown valueReference="1441108"/>
    <InitialUnknown valueReference="1441201"/>
    <InitialUnknown valueReference="1441202"/>
    <InitialUnknown valueReference="1441203"/>
    <InitialUnknown valueReference="1441204"/>
    <InitialUnknown valueReference="1441205"/>
    <InitialUnknown valueReference="1441206"/>
    <InitialUnknown valueReference="1441207"/>
    <InitialUnknown valueReference="1441208"/>
    <InitialUnknown valueReference="1450000"/>
    <InitialUnknown valueReference="1450101"/>
    <InitialUnknown valueReference="1450102"/>
    <InitialUnknown valueReference="1450201"/>
    <InitialUnknown valueReference="1450202"/>
    <InitialUnknown valueReference="1450301"/>
    <InitialUnknown valueReference="1450302"/>
    <InitialUnknown valueReference="1450303"/>
    <InitialUnknown valueReference="1450304"/>
    <InitialUnknown valueReference="1450305"/>
    <InitialUnknown valueReference="1450306"/>
    <InitialUnknown valueReference="1450307"/>
    <InitialUnknown valueReference="1450308"/>
    <InitialUnknown valueReference="1451101"/>
    <InitialUnknown valueReference="1451102"/>
    <InitialUnknown valueReference="1451103"/>
    <InitialUnknown valueReference="1451104"/>
    <InitialUnknown valueReference="1451105"/>
    <InitialUnknown valueReference="1451106"/>
    <InitialUnknown valueReference="1451107"/>
    <InitialUnknown valueReference="1451108"/>
    <InitialUnknown valueReference="1451201"/>
    <InitialUnknown valueReference="1451202"/>
    <InitialUnknown valueReference="1451203"/>
    <InitialUnknown valueReference="1451204"/>
    <InitialUnknown valueReference="1451205"/>
    <InitialUnknown valueReference="1451206"/>
    <InitialUnknown valueReference="1451207"/>
    <InitialUnknown valueReference="1451208"/>
    <InitialUnknown valueReference="1460000"/>
    <InitialUnknown valueReference="1460101"/>
    <InitialUnknown valueReference="1460102"/>
    <InitialUnknown valueReference="1460201"/>
    <InitialUnknown valueReference="1460202"/>
    <InitialUnknown valueReference="1460301"/>
    <InitialUnknown valueReference="1460302"/>
    <InitialUnknown valueReference="1460303"/>
    <InitialUnknown valueReference="1460304"/>
    <InitialUnknown valueReference="1460305"/>
    <InitialUnknown valueReference="1460306"/>
    <InitialUnknown valueReference="1460307"/>
    <InitialUnknown valueReference="1460308"/>
    <InitialUnknown valueReference="1461101"/>
    <InitialUnknown valueReference="1461102"/>
    <InitialUnknown valueReference="1461103"/>
    <InitialUnknown valueReference="1461104"/>
    <InitialUnknown valueReference="1461105"/>
    <InitialUnknown valueReference="1461106"/>
    <InitialUnknown valueReference="1461107"/>
    <InitialUnknown valueReference="1461108"/>
    <InitialUnknown valueReference="1461201"/>
    <InitialUnknown valueReference="1461202"/>
    <InitialUnknown valueReference="1461203"/>
    <InitialUnknown valueReference="1461204"/>
    <InitialUnknown valueReference="1461205"/>
    <InitialUnknown valueReference="1461206"/>
    <InitialUnknown valueReference="1461207"/>
    <InitialUnknown valueReference="1461208"/>
    <InitialUnknown valueReference="1470000"/>
    <InitialUnknown valueReference="1470101"/>
    <InitialUnknown valueReference="1470102"/>
    <InitialUnknown valueReference="1470201"/>
    <InitialUnknown valueReference="1470202"/>
    <InitialUnknown valueReference="1470301"/>
    <InitialUnknown valueReference="1470302"/>
    <InitialUnknown valueReference="1470303"/>
    <InitialUnknown valueReference="1470304"/>
    <InitialUnknown valueReference="1470305"/>
    <InitialUnknown valueReference="1470306"/>
    <InitialUnknown valueReference="1470307"/>
    <InitialUnknown valueReference="1470308"/>
    <InitialUnknown valueReference="1471101"/>
    <InitialUnknown valueReference="1471102"/>
    <InitialUnknown valueReference="1471103"/>
    <InitialUnknown valueReference="1471104"/>
    <InitialUnknown valueReference="1471105"/>
    <InitialUnknown valueReference="1471106"/>
    <InitialUnknown valueReference="1471107"/>
    <InitialUnknown valueReference="1471108"/>
    <InitialUnknown valueReference="1471201"/>
    <InitialUnknown valueReference="1471202"/>
    <InitialUnknown valueReference="1471203"/>
    <InitialUnknown valueReference="1471204"/>
    <InitialUnknown valueReference="1471205"/>
    <InitialUnknown valueReference="1471206"/>
    <InitialUnknown valueReference="1471207"/>
    <InitialUnknown valueReference="1471208"/>
    <InitialUnknown valueReference="1480000"/>
    <InitialUnknown valueReference="1480101"/>
    <InitialUnknown valueReference="1480102"/>
    <InitialUnknown valueReference="1480201"/>
    <InitialUnknown valueReference="1480202"/>
    <InitialUnknown valueReference="1480301"/>
    <InitialUnknown valueReference="1480302"/>
    <InitialUnknown valueReference="1480303"/>
    <InitialUnknown valueReference="1480304"/>
    <InitialUnknown valueReference="1480305"/>
    <InitialUnknown valueReference="1480306"/>
    <InitialUnknown valueReference="1480307"/>
    <InitialUnknown valueReference="1480308"/>
    <InitialUnknown valueReference="1481101"/>
    <InitialUnknown valueReference="1481102"/>
    <InitialUnknown valueReference="1481103"/>
    <InitialUnknown valueReference="1481104"/>
    <InitialUnknown valueReference="1481105"/>
    <InitialUnknown valueReference="1481106"/>
    <InitialUnknown valueReference="1481107"/>
    <InitialUnknown valueReference="1481108"/>
    <InitialUnknown valueReference="1481201"/>
    <InitialUnknown valueReference="1481202"/>
    <InitialUnknown valueReference="1481203"/>
    <InitialUnknown valueReference="1481204"/>
    <InitialUnknown valueReference="1481205"/>
    <InitialUnknown valueReference="1481206"/>
    <InitialUnknown valueReference="1481207"/>
    <InitialUnknown valueReference="1481208"/>
  </ModelStructure>
</fmiModelDescription>
