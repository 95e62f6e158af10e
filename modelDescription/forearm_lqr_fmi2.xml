<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Forearm LQR controller" guid="{c2d8e4a6-3b1f-4f7d-8e25-9a0b7c6d5e43}" description="LQR feedback of the forearm plant's proprioceptor signals onto its biceps and triceps excitations, u = un − K (C⁻¹y − xn), designed at the operating point" version="0.1.0" generationTool="forearm (cargo xtask)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="forearm_lqr" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Dimensionless">
      <Real quantity="Dimensionless" unit="1"/>
    </SimpleType>
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="MomentOfInertia">
      <Real quantity="MomentOfInertia" unit="kg.m2"/>
    </SimpleType>
    <SimpleType name="Acceleration">
      <Real quantity="Acceleration" unit="m/s2"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s"/>
    </SimpleType>
    <SimpleType name="TranslationalDampingConstant">
      <Real quantity="TranslationalDampingConstant" unit="kg/s"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s"/>
    </SimpleType>
    <SimpleType name="IntegralWeight">
      <Real quantity="IntegralWeight" unit="1/s2"/>
    </SimpleType>
    <SimpleType name="AngleIntegral">
      <Real quantity="AngleIntegral" unit="rad.s"/>
    </SimpleType>
    <SimpleType name="GainPerAngleIntegral">
      <Real quantity="GainPerAngleIntegral" unit="1/(rad.s)"/>
    </SimpleType>
    <SimpleType name="GainPerAngle">
      <Real quantity="GainPerAngle" unit="1/rad"/>
    </SimpleType>
    <SimpleType name="GainPerAngularVelocity">
      <Real quantity="GainPerAngularVelocity" unit="s/rad"/>
    </SimpleType>
    <SimpleType name="GainPerForce">
      <Real quantity="GainPerForce" unit="1/N"/>
    </SimpleType>
    <SimpleType name="GainPerVelocity">
      <Real quantity="GainPerVelocity" unit="s/m"/>
    </SimpleType>
    <SimpleType name="PassiveForceUnits" description="Scale of the parallel elastic force Fpe (3.25)">
      <Enumeration>
        <Item name="newtons" value="1" description="Fpe in N, as the thesis's code adds it"/>
        <Item name="max_isometric_force" value="2" description="Fpe as a fraction of Fo, as the thesis's text reads"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="HandInertia" description="Whether the hand mass adds to the moment of inertia">
      <Enumeration>
        <Item name="ignored" value="1" description="gravity moment only, as (4.15)"/>
        <Item name="point_mass" value="2" description="also Mw l² in J (a deviation from the thesis)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Geometry" description="Where the moment arms come from">
      <Enumeration>
        <Item name="thesis" value="1" description="the thesis's separate fits of moment arms (4.2), (4.3) and paths (A.3), (A.4): its model"/>
        <Item name="consistent" value="2" description="one fit: the moment arms (4.2), (4.3), each path their integral: conservative"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Strategy" description="LQR state weight Q of Chapter VIII">
      <Enumeration>
        <Item name="joint_position" value="1" description="Q(1,1) = 1/π, all else 0"/>
        <Item name="muscle_length" value="2" description="Q(1,1) = (r1(0)² + r2(0)²)/0.2, all else 0"/>
        <Item name="full_state" value="3" description="Q = CᵀC"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MovementGains" description="The feedback gains along a planned movement">
      <Enumeration>
        <Item name="time_varying" value="1" description="the finite-horizon LQR of the linearisation along the plan (discrete Riccati recursion backward from the infinite-horizon design at its end)"/>
        <Item name="scheduled" value="2" description="the gain schedule's gains at the plan's angle (schedule.* grid)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes: tendons turning slack or taut, initialisation, resets"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="Every call and every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="3.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real declaredType="Time"/>
    </ScalarVariable>
    <ScalarVariable name="u1" valueReference="1" description="Biceps excitation u1 = un1 − K1 (x̂ − xn), limited to [u_min, u_max]" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Dimensionless" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="u2" valueReference="2" description="Triceps excitation u2 = un2 − K2 (x̂ − xn), limited to [u_min, u_max]" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Dimensionless" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="y1" valueReference="11" description="joint angle receptor, θ/π" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y2" valueReference="12" description="joint velocity receptor, θ̇/10" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y3" valueReference="13" description="biceps Golgi tendon organ, Ft1/6000" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y4" valueReference="14" description="triceps Golgi tendon organ, Ft2/6000" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y5" valueReference="15" description="biceps spindle, r1(0) θ/π − Ft1/Kt1(6000 N) + l̇m1/10" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y6" valueReference="16" description="triceps spindle, r2(0) θ/π − Ft2/Kt2(6000 N) + l̇m2/10" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y7" valueReference="17" description="biceps Renshaw cell, a1" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y8" valueReference="18" description="triceps Renshaw cell, a2" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="forearm.mass" valueReference="100" description="Forearm mass m (Table 5.1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" min="0.0" max="50.0" start="1.43"/>
    </ScalarVariable>
    <ScalarVariable name="forearm.length" valueReference="101" description="Forearm length l, elbow to hand (Table 5.1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" min="0.0" max="2.0" start="0.333"/>
    </ScalarVariable>
    <ScalarVariable name="forearm.com_from_distal" valueReference="102" description="Distance c of the forearm's centre of mass from its distal end (Table 5.1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" min="0.0" max="2.0" start="0.165"/>
    </ScalarVariable>
    <ScalarVariable name="forearm.inertia" valueReference="103" description="Moment of inertia I of the forearm about its centre of mass (Table 5.1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" min="0.0" max="10.0" start="0.0575"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="104" description="Gravitational acceleration g" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Acceleration" min="0.0" max="100.0" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="hand_mass" valueReference="105" description="Mass Mw held in the hand (5 kg in Chapter V)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" min="0.0" max="500.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="biceps.muscle_mass" valueReference="110" description="Muscle mass Mm of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" min="0.0" max="10.0" start="0.432"/>
    </ScalarVariable>
    <ScalarVariable name="biceps.optimal_length" valueReference="111" description="Optimal fibre length lo of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" min="0.0" max="1.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="biceps.tendon_slack_length" valueReference="112" description="Tendon slack length lts of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" min="0.0" max="1.0" start="0.198"/>
    </ScalarVariable>
    <ScalarVariable name="biceps.max_velocity" valueReference="113" description="Maximal shortening velocity vmax of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Velocity" min="0.0" max="100.0" start="1.05"/>
    </ScalarVariable>
    <ScalarVariable name="biceps.damping" valueReference="114" description="Passive fibre viscosity Bm of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDampingConstant" min="0.0" max="100000.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="biceps.max_isometric_force" valueReference="115" description="Maximal isometric force Fo of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Force" min="0.0" max="100000.0" start="1950.0"/>
    </ScalarVariable>
    <ScalarVariable name="biceps.activation_time_constant" valueReference="116" description="Activation time constant τ of the biceps group (flexors) (3.3)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="biceps.activation_ratio" valueReference="117" description="Ratio β of activation to deactivation time constant of the biceps group (flexors)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" min="0.0" max="1.0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="triceps.muscle_mass" valueReference="120" description="Muscle mass Mm of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" min="0.0" max="10.0" start="0.357"/>
    </ScalarVariable>
    <ScalarVariable name="triceps.optimal_length" valueReference="121" description="Optimal fibre length lo of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" min="0.0" max="1.0" start="0.102"/>
    </ScalarVariable>
    <ScalarVariable name="triceps.tendon_slack_length" valueReference="122" description="Tendon slack length lts of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" min="0.0" max="1.0" start="0.1793"/>
    </ScalarVariable>
    <ScalarVariable name="triceps.max_velocity" valueReference="123" description="Maximal shortening velocity vmax of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Velocity" min="0.0" max="100.0" start="0.714"/>
    </ScalarVariable>
    <ScalarVariable name="triceps.damping" valueReference="124" description="Passive fibre viscosity Bm of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDampingConstant" min="0.0" max="100000.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="triceps.max_isometric_force" valueReference="125" description="Maximal isometric force Fo of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Force" min="0.0" max="100000.0" start="2200.0"/>
    </ScalarVariable>
    <ScalarVariable name="triceps.activation_time_constant" valueReference="126" description="Activation time constant τ of the triceps (extensor) (3.3)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="triceps.activation_ratio" valueReference="127" description="Ratio β of activation to deactivation time constant of the triceps (extensor)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" min="0.0" max="1.0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="passive_force_units" valueReference="201" description="Reading of the parallel elastic force" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="PassiveForceUnits" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="hand_inertia" valueReference="202" description="Whether the hand mass adds inertia" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="HandInertia" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="geometry" valueReference="203" description="Moment arms from the thesis's fits or from the paths (docs/reproduction.md, the geometry erratum)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Geometry" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="strategy" valueReference="500" description="LQR strategy (Chapter VIII)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Strategy" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="501" description="Scale r of the input weight R = r·diag(R1, R2)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" min="0.0" max="1000000.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="R1" valueReference="502" description="Input weight of the biceps excitation" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" min="0.0" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="R2" valueReference="503" description="Input weight of the triceps excitation" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" min="0.0" max="1000000000.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_min" valueReference="504" description="Lower limit of the excitations (excitation cannot be negative)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max" valueReference="505" description="Upper limit of the excitations" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="operating_angle" valueReference="506" description="Forearm angle θn of the operating point held (0: horizontal, the thesis's)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="reference.angle" valueReference="540" description="Reference angle θr that the controller follows when tracking or scheduling is true (ignored otherwise); with scheduling, clamped with a warning to [schedule.min_angle, schedule.max_angle]" causality="input" variability="continuous">
      <Real declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="reference.velocity" valueReference="541" description="Reference angular velocity θ̇r, the target of θ̇ when tracking or scheduling (leave at 0 for a reference whose derivative is unknown)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tracking" valueReference="542" description="Follow reference.angle and reference.velocity rather than hold operating_angle, with the design of operating_angle (scheduling follows the reference whatever this is)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="integral_action" valueReference="543" description="Integral action (LQI): the angle error's integral ξ = ∫(θ − θr) dt is a controller state, fed back with the gains K_integral of the augmented design; it stops integrating while every excitation it moves is held at u_min or u_max (anti-windup)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="integral_weight" valueReference="544" description="Weight of ξ in the LQI cost relative to the strategy's weight of θ: Q_ξ = integral_weight·Q(1,1), &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="IntegralWeight" min="0.0" max="1000000.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="scheduling" valueReference="545" description="Gain scheduling: the operating point, the holding excitations and the gains follow reference.angle, interpolated (cubic spline) between the designs of schedule.points angles from schedule.min_angle to schedule.max_angle, made at initialization (for the plant's parameters and geometry: set them on the controller too)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="schedule.min_angle" valueReference="546" description="First angle of the schedule's grid (the nominal forearm has operating points over [-1.004, 1.707] rad, [-0.945, 1.691] rad with geometry = consistent)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="-0.85"/>
    </ScalarVariable>
    <ScalarVariable name="schedule.max_angle" valueReference="547" description="Last angle of the schedule's grid" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="schedule.points" valueReference="548" description="Number of angles of the schedule's grid, evenly spaced; the calculated parameters schedule[j].* have room for 48, those beyond schedule.points repeat the last point, and without scheduling every point is the design of operating_angle" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="48" start="43"/>
    </ScalarVariable>
    <ScalarVariable name="feedforward" valueReference="549" description="With scheduling, feed forward the holding excitations un(θr) of the scheduled operating point; false: un of operating_angle, the feedback supplying the rest" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="feedback_delay" valueReference="550" description="Feedback delay: the law acts on the signals y as they were this long ago (exact at multiples of the communication step, linearly interpolated between communication points otherwise; before the start, the signals at the start)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" min="0.0" max="0.2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="predictor" valueReference="551" description="With a feedback delay, predict the present state from the delayed signals with the linear model of operating_angle and the excitations sent since (a model-based predictor)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="angle_error_integral" valueReference="552" description="The controller's state ξ = ∫(θ − θr) dt of the integral action (0 without it)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="model_following" valueReference="553" description="With integral action, a two-degree-of-freedom design: the controller runs an internal model of the nominal loop (the plant's equations with the controller's parameters, started at the first signals, under the law without integral action: state xm, excitation um), acts about it, u = um − K (x̂ − xm) − Kξ ξ, and integrates θ − θm: an arm the model predicts responds as without integral action, and ξ gathers only what the model does not predict" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="movement.file" valueReference="554" description="Path of a planned movement to play (the CSV of `cargo xtask optimize`: time, the excitations, the plant's states): read at the end of initialization, checked against this muscle set, and tracked about its states with its excitations fed forward (with integral_action, of θ − θ_plan; tracking, scheduling, model_following and predictor are refused with it); empty: no movement" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="movement.start_time" valueReference="555" description="Simulation time at which the plan's first row plays; before it the plan's first row is held, after its last row the last row, with its final gain" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="movement.gains" valueReference="556" description="The feedback gains along the plan" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="MovementGains" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="K_integral[1]" valueReference="560" description="LQI gain Kξ of the biceps excitation on ξ (0 without integral action)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="K_integral[2]" valueReference="561" description="LQI gain Kξ of the triceps excitation on ξ (0 without integral action)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="K[1,1]" valueReference="600" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="K[1,2]" valueReference="601" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="K[1,3]" valueReference="602" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="K[1,4]" valueReference="603" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="K[1,5]" valueReference="604" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="K[1,6]" valueReference="605" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="K[1,7]" valueReference="606" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="K[1,8]" valueReference="607" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="K[2,1]" valueReference="608" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="K[2,2]" valueReference="609" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="K[2,3]" valueReference="610" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="K[2,4]" valueReference="611" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="K[2,5]" valueReference="612" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="K[2,6]" valueReference="613" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="K[2,7]" valueReference="614" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="K[2,8]" valueReference="615" description="LQR gain K = R⁻¹BᵀP on the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (SI units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="x_op[1]" valueReference="620" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="x_op[2]" valueReference="621" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="x_op[3]" valueReference="622" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="x_op[4]" valueReference="623" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="x_op[5]" valueReference="624" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="x_op[6]" valueReference="625" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="x_op[7]" valueReference="626" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="x_op[8]" valueReference="627" description="Operating point xn: θ (rad), θ̇ (rad/s), Ft1, Ft2 (N), l̇m1, l̇m2 (m/s), a1, a2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="u_op[1]" valueReference="630" description="Operating point excitation un1 of the biceps" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="u_op[2]" valueReference="631" description="Operating point excitation un2 of the triceps" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].angle" valueReference="1010000" description="Angle of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].u_op[1]" valueReference="1010101" description="Holding excitation of the biceps of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].u_op[2]" valueReference="1010102" description="Holding excitation of the triceps of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K_integral[1]" valueReference="1010201" description="LQI gain Kξ of the biceps of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K_integral[2]" valueReference="1010202" description="LQI gain Kξ of the triceps of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].x_op[1]" valueReference="1010301" description="Operating state θ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].x_op[2]" valueReference="1010302" description="Operating state θ̇ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].x_op[3]" valueReference="1010303" description="Operating state Ft1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].x_op[4]" valueReference="1010304" description="Operating state Ft2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].x_op[5]" valueReference="1010305" description="Operating state l̇m1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].x_op[6]" valueReference="1010306" description="Operating state l̇m2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].x_op[7]" valueReference="1010307" description="Operating state a1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].x_op[8]" valueReference="1010308" description="Operating state a2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[1,1]" valueReference="1011101" description="Gain of the biceps on θ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[1,2]" valueReference="1011102" description="Gain of the biceps on θ̇ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[1,3]" valueReference="1011103" description="Gain of the biceps on Ft1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[1,4]" valueReference="1011104" description="Gain of the biceps on Ft2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[1,5]" valueReference="1011105" description="Gain of the biceps on l̇m1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[1,6]" valueReference="1011106" description="Gain of the biceps on l̇m2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[1,7]" valueReference="1011107" description="Gain of the biceps on a1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[1,8]" valueReference="1011108" description="Gain of the biceps on a2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[2,1]" valueReference="1011201" description="Gain of the triceps on θ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[2,2]" valueReference="1011202" description="Gain of the triceps on θ̇ of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[2,3]" valueReference="1011203" description="Gain of the triceps on Ft1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[2,4]" valueReference="1011204" description="Gain of the triceps on Ft2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[2,5]" valueReference="1011205" description="Gain of the triceps on l̇m1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[2,6]" valueReference="1011206" description="Gain of the triceps on l̇m2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[2,7]" valueReference="1011207" description="Gain of the triceps on a1 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[1].K[2,8]" valueReference="1011208" description="Gain of the triceps on a2 of the schedule's point 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].angle" valueReference="1020000" description="Angle of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].u_op[1]" valueReference="1020101" description="Holding excitation of the biceps of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].u_op[2]" valueReference="1020102" description="Holding excitation of the triceps of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K_integral[1]" valueReference="1020201" description="LQI gain Kξ of the biceps of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K_integral[2]" valueReference="1020202" description="LQI gain Kξ of the triceps of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].x_op[1]" valueReference="1020301" description="Operating state θ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].x_op[2]" valueReference="1020302" description="Operating state θ̇ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].x_op[3]" valueReference="1020303" description="Operating state Ft1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].x_op[4]" valueReference="1020304" description="Operating state Ft2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].x_op[5]" valueReference="1020305" description="Operating state l̇m1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].x_op[6]" valueReference="1020306" description="Operating state l̇m2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].x_op[7]" valueReference="1020307" description="Operating state a1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].x_op[8]" valueReference="1020308" description="Operating state a2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[1,1]" valueReference="1021101" description="Gain of the biceps on θ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[1,2]" valueReference="1021102" description="Gain of the biceps on θ̇ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[1,3]" valueReference="1021103" description="Gain of the biceps on Ft1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[1,4]" valueReference="1021104" description="Gain of the biceps on Ft2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[1,5]" valueReference="1021105" description="Gain of the biceps on l̇m1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[1,6]" valueReference="1021106" description="Gain of the biceps on l̇m2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[1,7]" valueReference="1021107" description="Gain of the biceps on a1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[1,8]" valueReference="1021108" description="Gain of the biceps on a2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[2,1]" valueReference="1021201" description="Gain of the triceps on θ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[2,2]" valueReference="1021202" description="Gain of the triceps on θ̇ of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[2,3]" valueReference="1021203" description="Gain of the triceps on Ft1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[2,4]" valueReference="1021204" description="Gain of the triceps on Ft2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[2,5]" valueReference="1021205" description="Gain of the triceps on l̇m1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[2,6]" valueReference="1021206" description="Gain of the triceps on l̇m2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[2,7]" valueReference="1021207" description="Gain of the triceps on a1 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[2].K[2,8]" valueReference="1021208" description="Gain of the triceps on a2 of the schedule's point 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].angle" valueReference="1030000" description="Angle of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].u_op[1]" valueReference="1030101" description="Holding excitation of the biceps of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].u_op[2]" valueReference="1030102" description="Holding excitation of the triceps of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K_integral[1]" valueReference="1030201" description="LQI gain Kξ of the biceps of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K_integral[2]" valueReference="1030202" description="LQI gain Kξ of the triceps of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].x_op[1]" valueReference="1030301" description="Operating state θ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].x_op[2]" valueReference="1030302" description="Operating state θ̇ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].x_op[3]" valueReference="1030303" description="Operating state Ft1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].x_op[4]" valueReference="1030304" description="Operating state Ft2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].x_op[5]" valueReference="1030305" description="Operating state l̇m1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].x_op[6]" valueReference="1030306" description="Operating state l̇m2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].x_op[7]" valueReference="1030307" description="Operating state a1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].x_op[8]" valueReference="1030308" description="Operating state a2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[1,1]" valueReference="1031101" description="Gain of the biceps on θ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[1,2]" valueReference="1031102" description="Gain of the biceps on θ̇ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[1,3]" valueReference="1031103" description="Gain of the biceps on Ft1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[1,4]" valueReference="1031104" description="Gain of the biceps on Ft2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[1,5]" valueReference="1031105" description="Gain of the biceps on l̇m1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[1,6]" valueReference="1031106" description="Gain of the biceps on l̇m2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[1,7]" valueReference="1031107" description="Gain of the biceps on a1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[1,8]" valueReference="1031108" description="Gain of the biceps on a2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[2,1]" valueReference="1031201" description="Gain of the triceps on θ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[2,2]" valueReference="1031202" description="Gain of the triceps on θ̇ of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[2,3]" valueReference="1031203" description="Gain of the triceps on Ft1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[2,4]" valueReference="1031204" description="Gain of the triceps on Ft2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[2,5]" valueReference="1031205" description="Gain of the triceps on l̇m1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[2,6]" valueReference="1031206" description="Gain of the triceps on l̇m2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[2,7]" valueReference="1031207" description="Gain of the triceps on a1 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[3].K[2,8]" valueReference="1031208" description="Gain of the triceps on a2 of the schedule's point 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].angle" valueReference="1040000" description="Angle of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].u_op[1]" valueReference="1040101" description="Holding excitation of the biceps of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].u_op[2]" valueReference="1040102" description="Holding excitation of the triceps of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K_integral[1]" valueReference="1040201" description="LQI gain Kξ of the biceps of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K_integral[2]" valueReference="1040202" description="LQI gain Kξ of the triceps of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].x_op[1]" valueReference="1040301" description="Operating state θ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].x_op[2]" valueReference="1040302" description="Operating state θ̇ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].x_op[3]" valueReference="1040303" description="Operating state Ft1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].x_op[4]" valueReference="1040304" description="Operating state Ft2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].x_op[5]" valueReference="1040305" description="Operating state l̇m1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].x_op[6]" valueReference="1040306" description="Operating state l̇m2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].x_op[7]" valueReference="1040307" description="Operating state a1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].x_op[8]" valueReference="1040308" description="Operating state a2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[1,1]" valueReference="1041101" description="Gain of the biceps on θ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[1,2]" valueReference="1041102" description="Gain of the biceps on θ̇ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[1,3]" valueReference="1041103" description="Gain of the biceps on Ft1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[1,4]" valueReference="1041104" description="Gain of the biceps on Ft2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[1,5]" valueReference="1041105" description="Gain of the biceps on l̇m1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[1,6]" valueReference="1041106" description="Gain of the biceps on l̇m2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[1,7]" valueReference="1041107" description="Gain of the biceps on a1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[1,8]" valueReference="1041108" description="Gain of the biceps on a2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[2,1]" valueReference="1041201" description="Gain of the triceps on θ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[2,2]" valueReference="1041202" description="Gain of the triceps on θ̇ of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[2,3]" valueReference="1041203" description="Gain of the triceps on Ft1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[2,4]" valueReference="1041204" description="Gain of the triceps on Ft2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[2,5]" valueReference="1041205" description="Gain of the triceps on l̇m1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[2,6]" valueReference="1041206" description="Gain of the triceps on l̇m2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[2,7]" valueReference="1041207" description="Gain of the triceps on a1 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[4].K[2,8]" valueReference="1041208" description="Gain of the triceps on a2 of the schedule's point 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].angle" valueReference="1050000" description="Angle of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].u_op[1]" valueReference="1050101" description="Holding excitation of the biceps of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].u_op[2]" valueReference="1050102" description="Holding excitation of the triceps of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K_integral[1]" valueReference="1050201" description="LQI gain Kξ of the biceps of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K_integral[2]" valueReference="1050202" description="LQI gain Kξ of the triceps of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].x_op[1]" valueReference="1050301" description="Operating state θ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].x_op[2]" valueReference="1050302" description="Operating state θ̇ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].x_op[3]" valueReference="1050303" description="Operating state Ft1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].x_op[4]" valueReference="1050304" description="Operating state Ft2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].x_op[5]" valueReference="1050305" description="Operating state l̇m1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].x_op[6]" valueReference="1050306" description="Operating state l̇m2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].x_op[7]" valueReference="1050307" description="Operating state a1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].x_op[8]" valueReference="1050308" description="Operating state a2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[1,1]" valueReference="1051101" description="Gain of the biceps on θ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[1,2]" valueReference="1051102" description="Gain of the biceps on θ̇ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[1,3]" valueReference="1051103" description="Gain of the biceps on Ft1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[1,4]" valueReference="1051104" description="Gain of the biceps on Ft2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[1,5]" valueReference="1051105" description="Gain of the biceps on l̇m1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[1,6]" valueReference="1051106" description="Gain of the biceps on l̇m2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[1,7]" valueReference="1051107" description="Gain of the biceps on a1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[1,8]" valueReference="1051108" description="Gain of the biceps on a2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[2,1]" valueReference="1051201" description="Gain of the triceps on θ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[2,2]" valueReference="1051202" description="Gain of the triceps on θ̇ of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[2,3]" valueReference="1051203" description="Gain of the triceps on Ft1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[2,4]" valueReference="1051204" description="Gain of the triceps on Ft2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[2,5]" valueReference="1051205" description="Gain of the triceps on l̇m1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[2,6]" valueReference="1051206" description="Gain of the triceps on l̇m2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[2,7]" valueReference="1051207" description="Gain of the triceps on a1 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[5].K[2,8]" valueReference="1051208" description="Gain of the triceps on a2 of the schedule's point 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].angle" valueReference="1060000" description="Angle of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].u_op[1]" valueReference="1060101" description="Holding excitation of the biceps of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].u_op[2]" valueReference="1060102" description="Holding excitation of the triceps of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K_integral[1]" valueReference="1060201" description="LQI gain Kξ of the biceps of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K_integral[2]" valueReference="1060202" description="LQI gain Kξ of the triceps of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].x_op[1]" valueReference="1060301" description="Operating state θ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].x_op[2]" valueReference="1060302" description="Operating state θ̇ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].x_op[3]" valueReference="1060303" description="Operating state Ft1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].x_op[4]" valueReference="1060304" description="Operating state Ft2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].x_op[5]" valueReference="1060305" description="Operating state l̇m1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].x_op[6]" valueReference="1060306" description="Operating state l̇m2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].x_op[7]" valueReference="1060307" description="Operating state a1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].x_op[8]" valueReference="1060308" description="Operating state a2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[1,1]" valueReference="1061101" description="Gain of the biceps on θ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[1,2]" valueReference="1061102" description="Gain of the biceps on θ̇ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[1,3]" valueReference="1061103" description="Gain of the biceps on Ft1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[1,4]" valueReference="1061104" description="Gain of the biceps on Ft2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[1,5]" valueReference="1061105" description="Gain of the biceps on l̇m1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[1,6]" valueReference="1061106" description="Gain of the biceps on l̇m2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[1,7]" valueReference="1061107" description="Gain of the biceps on a1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[1,8]" valueReference="1061108" description="Gain of the biceps on a2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[2,1]" valueReference="1061201" description="Gain of the triceps on θ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[2,2]" valueReference="1061202" description="Gain of the triceps on θ̇ of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[2,3]" valueReference="1061203" description="Gain of the triceps on Ft1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[2,4]" valueReference="1061204" description="Gain of the triceps on Ft2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[2,5]" valueReference="1061205" description="Gain of the triceps on l̇m1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[2,6]" valueReference="1061206" description="Gain of the triceps on l̇m2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[2,7]" valueReference="1061207" description="Gain of the triceps on a1 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[6].K[2,8]" valueReference="1061208" description="Gain of the triceps on a2 of the schedule's point 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].angle" valueReference="1070000" description="Angle of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].u_op[1]" valueReference="1070101" description="Holding excitation of the biceps of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].u_op[2]" valueReference="1070102" description="Holding excitation of the triceps of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K_integral[1]" valueReference="1070201" description="LQI gain Kξ of the biceps of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K_integral[2]" valueReference="1070202" description="LQI gain Kξ of the triceps of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].x_op[1]" valueReference="1070301" description="Operating state θ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].x_op[2]" valueReference="1070302" description="Operating state θ̇ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].x_op[3]" valueReference="1070303" description="Operating state Ft1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].x_op[4]" valueReference="1070304" description="Operating state Ft2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].x_op[5]" valueReference="1070305" description="Operating state l̇m1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].x_op[6]" valueReference="1070306" description="Operating state l̇m2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].x_op[7]" valueReference="1070307" description="Operating state a1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].x_op[8]" valueReference="1070308" description="Operating state a2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[1,1]" valueReference="1071101" description="Gain of the biceps on θ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[1,2]" valueReference="1071102" description="Gain of the biceps on θ̇ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[1,3]" valueReference="1071103" description="Gain of the biceps on Ft1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[1,4]" valueReference="1071104" description="Gain of the biceps on Ft2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[1,5]" valueReference="1071105" description="Gain of the biceps on l̇m1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[1,6]" valueReference="1071106" description="Gain of the biceps on l̇m2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[1,7]" valueReference="1071107" description="Gain of the biceps on a1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[1,8]" valueReference="1071108" description="Gain of the biceps on a2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[2,1]" valueReference="1071201" description="Gain of the triceps on θ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[2,2]" valueReference="1071202" description="Gain of the triceps on θ̇ of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[2,3]" valueReference="1071203" description="Gain of the triceps on Ft1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[2,4]" valueReference="1071204" description="Gain of the triceps on Ft2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[2,5]" valueReference="1071205" description="Gain of the triceps on l̇m1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[2,6]" valueReference="1071206" description="Gain of the triceps on l̇m2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[2,7]" valueReference="1071207" description="Gain of the triceps on a1 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[7].K[2,8]" valueReference="1071208" description="Gain of the triceps on a2 of the schedule's point 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].angle" valueReference="1080000" description="Angle of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].u_op[1]" valueReference="1080101" description="Holding excitation of the biceps of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].u_op[2]" valueReference="1080102" description="Holding excitation of the triceps of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K_integral[1]" valueReference="1080201" description="LQI gain Kξ of the biceps of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K_integral[2]" valueReference="1080202" description="LQI gain Kξ of the triceps of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].x_op[1]" valueReference="1080301" description="Operating state θ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].x_op[2]" valueReference="1080302" description="Operating state θ̇ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].x_op[3]" valueReference="1080303" description="Operating state Ft1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].x_op[4]" valueReference="1080304" description="Operating state Ft2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].x_op[5]" valueReference="1080305" description="Operating state l̇m1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].x_op[6]" valueReference="1080306" description="Operating state l̇m2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].x_op[7]" valueReference="1080307" description="Operating state a1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].x_op[8]" valueReference="1080308" description="Operating state a2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[1,1]" valueReference="1081101" description="Gain of the biceps on θ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[1,2]" valueReference="1081102" description="Gain of the biceps on θ̇ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[1,3]" valueReference="1081103" description="Gain of the biceps on Ft1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[1,4]" valueReference="1081104" description="Gain of the biceps on Ft2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[1,5]" valueReference="1081105" description="Gain of the biceps on l̇m1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[1,6]" valueReference="1081106" description="Gain of the biceps on l̇m2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[1,7]" valueReference="1081107" description="Gain of the biceps on a1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[1,8]" valueReference="1081108" description="Gain of the biceps on a2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[2,1]" valueReference="1081201" description="Gain of the triceps on θ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[2,2]" valueReference="1081202" description="Gain of the triceps on θ̇ of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[2,3]" valueReference="1081203" description="Gain of the triceps on Ft1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[2,4]" valueReference="1081204" description="Gain of the triceps on Ft2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[2,5]" valueReference="1081205" description="Gain of the triceps on l̇m1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[2,6]" valueReference="1081206" description="Gain of the triceps on l̇m2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[2,7]" valueReference="1081207" description="Gain of the triceps on a1 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[8].K[2,8]" valueReference="1081208" description="Gain of the triceps on a2 of the schedule's point 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].angle" valueReference="1090000" description="Angle of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].u_op[1]" valueReference="1090101" description="Holding excitation of the biceps of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].u_op[2]" valueReference="1090102" description="Holding excitation of the triceps of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K_integral[1]" valueReference="1090201" description="LQI gain Kξ of the biceps of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K_integral[2]" valueReference="1090202" description="LQI gain Kξ of the triceps of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].x_op[1]" valueReference="1090301" description="Operating state θ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].x_op[2]" valueReference="1090302" description="Operating state θ̇ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].x_op[3]" valueReference="1090303" description="Operating state Ft1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].x_op[4]" valueReference="1090304" description="Operating state Ft2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].x_op[5]" valueReference="1090305" description="Operating state l̇m1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].x_op[6]" valueReference="1090306" description="Operating state l̇m2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].x_op[7]" valueReference="1090307" description="Operating state a1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].x_op[8]" valueReference="1090308" description="Operating state a2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[1,1]" valueReference="1091101" description="Gain of the biceps on θ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[1,2]" valueReference="1091102" description="Gain of the biceps on θ̇ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[1,3]" valueReference="1091103" description="Gain of the biceps on Ft1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[1,4]" valueReference="1091104" description="Gain of the biceps on Ft2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[1,5]" valueReference="1091105" description="Gain of the biceps on l̇m1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[1,6]" valueReference="1091106" description="Gain of the biceps on l̇m2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[1,7]" valueReference="1091107" description="Gain of the biceps on a1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[1,8]" valueReference="1091108" description="Gain of the biceps on a2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[2,1]" valueReference="1091201" description="Gain of the triceps on θ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[2,2]" valueReference="1091202" description="Gain of the triceps on θ̇ of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[2,3]" valueReference="1091203" description="Gain of the triceps on Ft1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[2,4]" valueReference="1091204" description="Gain of the triceps on Ft2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[2,5]" valueReference="1091205" description="Gain of the triceps on l̇m1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[2,6]" valueReference="1091206" description="Gain of the triceps on l̇m2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[2,7]" valueReference="1091207" description="Gain of the triceps on a1 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[9].K[2,8]" valueReference="1091208" description="Gain of the triceps on a2 of the schedule's point 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].angle" valueReference="1100000" description="Angle of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].u_op[1]" valueReference="1100101" description="Holding excitation of the biceps of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].u_op[2]" valueReference="1100102" description="Holding excitation of the triceps of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K_integral[1]" valueReference="1100201" description="LQI gain Kξ of the biceps of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K_integral[2]" valueReference="1100202" description="LQI gain Kξ of the triceps of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].x_op[1]" valueReference="1100301" description="Operating state θ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].x_op[2]" valueReference="1100302" description="Operating state θ̇ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].x_op[3]" valueReference="1100303" description="Operating state Ft1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].x_op[4]" valueReference="1100304" description="Operating state Ft2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].x_op[5]" valueReference="1100305" description="Operating state l̇m1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].x_op[6]" valueReference="1100306" description="Operating state l̇m2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].x_op[7]" valueReference="1100307" description="Operating state a1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].x_op[8]" valueReference="1100308" description="Operating state a2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[1,1]" valueReference="1101101" description="Gain of the biceps on θ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[1,2]" valueReference="1101102" description="Gain of the biceps on θ̇ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[1,3]" valueReference="1101103" description="Gain of the biceps on Ft1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[1,4]" valueReference="1101104" description="Gain of the biceps on Ft2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[1,5]" valueReference="1101105" description="Gain of the biceps on l̇m1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[1,6]" valueReference="1101106" description="Gain of the biceps on l̇m2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[1,7]" valueReference="1101107" description="Gain of the biceps on a1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[1,8]" valueReference="1101108" description="Gain of the biceps on a2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[2,1]" valueReference="1101201" description="Gain of the triceps on θ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[2,2]" valueReference="1101202" description="Gain of the triceps on θ̇ of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[2,3]" valueReference="1101203" description="Gain of the triceps on Ft1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[2,4]" valueReference="1101204" description="Gain of the triceps on Ft2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[2,5]" valueReference="1101205" description="Gain of the triceps on l̇m1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[2,6]" valueReference="1101206" description="Gain of the triceps on l̇m2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[2,7]" valueReference="1101207" description="Gain of the triceps on a1 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[10].K[2,8]" valueReference="1101208" description="Gain of the triceps on a2 of the schedule's point 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].angle" valueReference="1110000" description="Angle of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].u_op[1]" valueReference="1110101" description="Holding excitation of the biceps of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].u_op[2]" valueReference="1110102" description="Holding excitation of the triceps of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K_integral[1]" valueReference="1110201" description="LQI gain Kξ of the biceps of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K_integral[2]" valueReference="1110202" description="LQI gain Kξ of the triceps of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].x_op[1]" valueReference="1110301" description="Operating state θ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].x_op[2]" valueReference="1110302" description="Operating state θ̇ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].x_op[3]" valueReference="1110303" description="Operating state Ft1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].x_op[4]" valueReference="1110304" description="Operating state Ft2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].x_op[5]" valueReference="1110305" description="Operating state l̇m1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].x_op[6]" valueReference="1110306" description="Operating state l̇m2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].x_op[7]" valueReference="1110307" description="Operating state a1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].x_op[8]" valueReference="1110308" description="Operating state a2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[1,1]" valueReference="1111101" description="Gain of the biceps on θ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[1,2]" valueReference="1111102" description="Gain of the biceps on θ̇ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[1,3]" valueReference="1111103" description="Gain of the biceps on Ft1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[1,4]" valueReference="1111104" description="Gain of the biceps on Ft2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[1,5]" valueReference="1111105" description="Gain of the biceps on l̇m1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[1,6]" valueReference="1111106" description="Gain of the biceps on l̇m2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[1,7]" valueReference="1111107" description="Gain of the biceps on a1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[1,8]" valueReference="1111108" description="Gain of the biceps on a2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[2,1]" valueReference="1111201" description="Gain of the triceps on θ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[2,2]" valueReference="1111202" description="Gain of the triceps on θ̇ of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[2,3]" valueReference="1111203" description="Gain of the triceps on Ft1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[2,4]" valueReference="1111204" description="Gain of the triceps on Ft2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[2,5]" valueReference="1111205" description="Gain of the triceps on l̇m1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[2,6]" valueReference="1111206" description="Gain of the triceps on l̇m2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[2,7]" valueReference="1111207" description="Gain of the triceps on a1 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[11].K[2,8]" valueReference="1111208" description="Gain of the triceps on a2 of the schedule's point 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].angle" valueReference="1120000" description="Angle of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].u_op[1]" valueReference="1120101" description="Holding excitation of the biceps of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].u_op[2]" valueReference="1120102" description="Holding excitation of the triceps of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K_integral[1]" valueReference="1120201" description="LQI gain Kξ of the biceps of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K_integral[2]" valueReference="1120202" description="LQI gain Kξ of the triceps of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].x_op[1]" valueReference="1120301" description="Operating state θ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].x_op[2]" valueReference="1120302" description="Operating state θ̇ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].x_op[3]" valueReference="1120303" description="Operating state Ft1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].x_op[4]" valueReference="1120304" description="Operating state Ft2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].x_op[5]" valueReference="1120305" description="Operating state l̇m1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].x_op[6]" valueReference="1120306" description="Operating state l̇m2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].x_op[7]" valueReference="1120307" description="Operating state a1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].x_op[8]" valueReference="1120308" description="Operating state a2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[1,1]" valueReference="1121101" description="Gain of the biceps on θ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[1,2]" valueReference="1121102" description="Gain of the biceps on θ̇ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[1,3]" valueReference="1121103" description="Gain of the biceps on Ft1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[1,4]" valueReference="1121104" description="Gain of the biceps on Ft2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[1,5]" valueReference="1121105" description="Gain of the biceps on l̇m1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[1,6]" valueReference="1121106" description="Gain of the biceps on l̇m2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[1,7]" valueReference="1121107" description="Gain of the biceps on a1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[1,8]" valueReference="1121108" description="Gain of the biceps on a2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[2,1]" valueReference="1121201" description="Gain of the triceps on θ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[2,2]" valueReference="1121202" description="Gain of the triceps on θ̇ of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[2,3]" valueReference="1121203" description="Gain of the triceps on Ft1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[2,4]" valueReference="1121204" description="Gain of the triceps on Ft2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[2,5]" valueReference="1121205" description="Gain of the triceps on l̇m1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[2,6]" valueReference="1121206" description="Gain of the triceps on l̇m2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[2,7]" valueReference="1121207" description="Gain of the triceps on a1 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[12].K[2,8]" valueReference="1121208" description="Gain of the triceps on a2 of the schedule's point 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].angle" valueReference="1130000" description="Angle of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].u_op[1]" valueReference="1130101" description="Holding excitation of the biceps of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].u_op[2]" valueReference="1130102" description="Holding excitation of the triceps of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K_integral[1]" valueReference="1130201" description="LQI gain Kξ of the biceps of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K_integral[2]" valueReference="1130202" description="LQI gain Kξ of the triceps of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].x_op[1]" valueReference="1130301" description="Operating state θ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].x_op[2]" valueReference="1130302" description="Operating state θ̇ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].x_op[3]" valueReference="1130303" description="Operating state Ft1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].x_op[4]" valueReference="1130304" description="Operating state Ft2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].x_op[5]" valueReference="1130305" description="Operating state l̇m1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].x_op[6]" valueReference="1130306" description="Operating state l̇m2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].x_op[7]" valueReference="1130307" description="Operating state a1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].x_op[8]" valueReference="1130308" description="Operating state a2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[1,1]" valueReference="1131101" description="Gain of the biceps on θ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[1,2]" valueReference="1131102" description="Gain of the biceps on θ̇ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[1,3]" valueReference="1131103" description="Gain of the biceps on Ft1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[1,4]" valueReference="1131104" description="Gain of the biceps on Ft2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[1,5]" valueReference="1131105" description="Gain of the biceps on l̇m1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[1,6]" valueReference="1131106" description="Gain of the biceps on l̇m2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[1,7]" valueReference="1131107" description="Gain of the biceps on a1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[1,8]" valueReference="1131108" description="Gain of the biceps on a2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[2,1]" valueReference="1131201" description="Gain of the triceps on θ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[2,2]" valueReference="1131202" description="Gain of the triceps on θ̇ of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[2,3]" valueReference="1131203" description="Gain of the triceps on Ft1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[2,4]" valueReference="1131204" description="Gain of the triceps on Ft2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[2,5]" valueReference="1131205" description="Gain of the triceps on l̇m1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[2,6]" valueReference="1131206" description="Gain of the triceps on l̇m2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[2,7]" valueReference="1131207" description="Gain of the triceps on a1 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[13].K[2,8]" valueReference="1131208" description="Gain of the triceps on a2 of the schedule's point 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].angle" valueReference="1140000" description="Angle of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].u_op[1]" valueReference="1140101" description="Holding excitation of the biceps of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].u_op[2]" valueReference="1140102" description="Holding excitation of the triceps of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K_integral[1]" valueReference="1140201" description="LQI gain Kξ of the biceps of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K_integral[2]" valueReference="1140202" description="LQI gain Kξ of the triceps of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].x_op[1]" valueReference="1140301" description="Operating state θ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].x_op[2]" valueReference="1140302" description="Operating state θ̇ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].x_op[3]" valueReference="1140303" description="Operating state Ft1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].x_op[4]" valueReference="1140304" description="Operating state Ft2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].x_op[5]" valueReference="1140305" description="Operating state l̇m1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].x_op[6]" valueReference="1140306" description="Operating state l̇m2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].x_op[7]" valueReference="1140307" description="Operating state a1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].x_op[8]" valueReference="1140308" description="Operating state a2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[1,1]" valueReference="1141101" description="Gain of the biceps on θ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[1,2]" valueReference="1141102" description="Gain of the biceps on θ̇ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[1,3]" valueReference="1141103" description="Gain of the biceps on Ft1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[1,4]" valueReference="1141104" description="Gain of the biceps on Ft2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[1,5]" valueReference="1141105" description="Gain of the biceps on l̇m1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[1,6]" valueReference="1141106" description="Gain of the biceps on l̇m2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[1,7]" valueReference="1141107" description="Gain of the biceps on a1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[1,8]" valueReference="1141108" description="Gain of the biceps on a2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[2,1]" valueReference="1141201" description="Gain of the triceps on θ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[2,2]" valueReference="1141202" description="Gain of the triceps on θ̇ of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[2,3]" valueReference="1141203" description="Gain of the triceps on Ft1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[2,4]" valueReference="1141204" description="Gain of the triceps on Ft2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[2,5]" valueReference="1141205" description="Gain of the triceps on l̇m1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[2,6]" valueReference="1141206" description="Gain of the triceps on l̇m2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[2,7]" valueReference="1141207" description="Gain of the triceps on a1 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[14].K[2,8]" valueReference="1141208" description="Gain of the triceps on a2 of the schedule's point 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].angle" valueReference="1150000" description="Angle of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].u_op[1]" valueReference="1150101" description="Holding excitation of the biceps of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].u_op[2]" valueReference="1150102" description="Holding excitation of the triceps of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K_integral[1]" valueReference="1150201" description="LQI gain Kξ of the biceps of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K_integral[2]" valueReference="1150202" description="LQI gain Kξ of the triceps of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].x_op[1]" valueReference="1150301" description="Operating state θ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].x_op[2]" valueReference="1150302" description="Operating state θ̇ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].x_op[3]" valueReference="1150303" description="Operating state Ft1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].x_op[4]" valueReference="1150304" description="Operating state Ft2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].x_op[5]" valueReference="1150305" description="Operating state l̇m1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].x_op[6]" valueReference="1150306" description="Operating state l̇m2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].x_op[7]" valueReference="1150307" description="Operating state a1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].x_op[8]" valueReference="1150308" description="Operating state a2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[1,1]" valueReference="1151101" description="Gain of the biceps on θ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[1,2]" valueReference="1151102" description="Gain of the biceps on θ̇ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[1,3]" valueReference="1151103" description="Gain of the biceps on Ft1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[1,4]" valueReference="1151104" description="Gain of the biceps on Ft2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[1,5]" valueReference="1151105" description="Gain of the biceps on l̇m1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[1,6]" valueReference="1151106" description="Gain of the biceps on l̇m2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[1,7]" valueReference="1151107" description="Gain of the biceps on a1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[1,8]" valueReference="1151108" description="Gain of the biceps on a2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[2,1]" valueReference="1151201" description="Gain of the triceps on θ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[2,2]" valueReference="1151202" description="Gain of the triceps on θ̇ of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[2,3]" valueReference="1151203" description="Gain of the triceps on Ft1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[2,4]" valueReference="1151204" description="Gain of the triceps on Ft2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[2,5]" valueReference="1151205" description="Gain of the triceps on l̇m1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[2,6]" valueReference="1151206" description="Gain of the triceps on l̇m2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[2,7]" valueReference="1151207" description="Gain of the triceps on a1 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[15].K[2,8]" valueReference="1151208" description="Gain of the triceps on a2 of the schedule's point 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].angle" valueReference="1160000" description="Angle of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].u_op[1]" valueReference="1160101" description="Holding excitation of the biceps of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].u_op[2]" valueReference="1160102" description="Holding excitation of the triceps of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K_integral[1]" valueReference="1160201" description="LQI gain Kξ of the biceps of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K_integral[2]" valueReference="1160202" description="LQI gain Kξ of the triceps of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].x_op[1]" valueReference="1160301" description="Operating state θ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].x_op[2]" valueReference="1160302" description="Operating state θ̇ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].x_op[3]" valueReference="1160303" description="Operating state Ft1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].x_op[4]" valueReference="1160304" description="Operating state Ft2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].x_op[5]" valueReference="1160305" description="Operating state l̇m1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].x_op[6]" valueReference="1160306" description="Operating state l̇m2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].x_op[7]" valueReference="1160307" description="Operating state a1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].x_op[8]" valueReference="1160308" description="Operating state a2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[1,1]" valueReference="1161101" description="Gain of the biceps on θ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[1,2]" valueReference="1161102" description="Gain of the biceps on θ̇ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[1,3]" valueReference="1161103" description="Gain of the biceps on Ft1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[1,4]" valueReference="1161104" description="Gain of the biceps on Ft2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[1,5]" valueReference="1161105" description="Gain of the biceps on l̇m1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[1,6]" valueReference="1161106" description="Gain of the biceps on l̇m2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[1,7]" valueReference="1161107" description="Gain of the biceps on a1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[1,8]" valueReference="1161108" description="Gain of the biceps on a2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[2,1]" valueReference="1161201" description="Gain of the triceps on θ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[2,2]" valueReference="1161202" description="Gain of the triceps on θ̇ of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[2,3]" valueReference="1161203" description="Gain of the triceps on Ft1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[2,4]" valueReference="1161204" description="Gain of the triceps on Ft2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[2,5]" valueReference="1161205" description="Gain of the triceps on l̇m1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[2,6]" valueReference="1161206" description="Gain of the triceps on l̇m2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[2,7]" valueReference="1161207" description="Gain of the triceps on a1 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[16].K[2,8]" valueReference="1161208" description="Gain of the triceps on a2 of the schedule's point 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].angle" valueReference="1170000" description="Angle of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].u_op[1]" valueReference="1170101" description="Holding excitation of the biceps of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].u_op[2]" valueReference="1170102" description="Holding excitation of the triceps of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K_integral[1]" valueReference="1170201" description="LQI gain Kξ of the biceps of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K_integral[2]" valueReference="1170202" description="LQI gain Kξ of the triceps of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].x_op[1]" valueReference="1170301" description="Operating state θ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].x_op[2]" valueReference="1170302" description="Operating state θ̇ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].x_op[3]" valueReference="1170303" description="Operating state Ft1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].x_op[4]" valueReference="1170304" description="Operating state Ft2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].x_op[5]" valueReference="1170305" description="Operating state l̇m1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].x_op[6]" valueReference="1170306" description="Operating state l̇m2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].x_op[7]" valueReference="1170307" description="Operating state a1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].x_op[8]" valueReference="1170308" description="Operating state a2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[1,1]" valueReference="1171101" description="Gain of the biceps on θ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[1,2]" valueReference="1171102" description="Gain of the biceps on θ̇ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[1,3]" valueReference="1171103" description="Gain of the biceps on Ft1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[1,4]" valueReference="1171104" description="Gain of the biceps on Ft2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[1,5]" valueReference="1171105" description="Gain of the biceps on l̇m1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[1,6]" valueReference="1171106" description="Gain of the biceps on l̇m2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[1,7]" valueReference="1171107" description="Gain of the biceps on a1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[1,8]" valueReference="1171108" description="Gain of the biceps on a2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[2,1]" valueReference="1171201" description="Gain of the triceps on θ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[2,2]" valueReference="1171202" description="Gain of the triceps on θ̇ of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[2,3]" valueReference="1171203" description="Gain of the triceps on Ft1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[2,4]" valueReference="1171204" description="Gain of the triceps on Ft2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[2,5]" valueReference="1171205" description="Gain of the triceps on l̇m1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[2,6]" valueReference="1171206" description="Gain of the triceps on l̇m2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[2,7]" valueReference="1171207" description="Gain of the triceps on a1 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[17].K[2,8]" valueReference="1171208" description="Gain of the triceps on a2 of the schedule's point 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].angle" valueReference="1180000" description="Angle of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].u_op[1]" valueReference="1180101" description="Holding excitation of the biceps of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].u_op[2]" valueReference="1180102" description="Holding excitation of the triceps of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K_integral[1]" valueReference="1180201" description="LQI gain Kξ of the biceps of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K_integral[2]" valueReference="1180202" description="LQI gain Kξ of the triceps of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].x_op[1]" valueReference="1180301" description="Operating state θ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].x_op[2]" valueReference="1180302" description="Operating state θ̇ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].x_op[3]" valueReference="1180303" description="Operating state Ft1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].x_op[4]" valueReference="1180304" description="Operating state Ft2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].x_op[5]" valueReference="1180305" description="Operating state l̇m1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].x_op[6]" valueReference="1180306" description="Operating state l̇m2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].x_op[7]" valueReference="1180307" description="Operating state a1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].x_op[8]" valueReference="1180308" description="Operating state a2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[1,1]" valueReference="1181101" description="Gain of the biceps on θ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[1,2]" valueReference="1181102" description="Gain of the biceps on θ̇ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[1,3]" valueReference="1181103" description="Gain of the biceps on Ft1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[1,4]" valueReference="1181104" description="Gain of the biceps on Ft2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[1,5]" valueReference="1181105" description="Gain of the biceps on l̇m1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[1,6]" valueReference="1181106" description="Gain of the biceps on l̇m2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[1,7]" valueReference="1181107" description="Gain of the biceps on a1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[1,8]" valueReference="1181108" description="Gain of the biceps on a2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[2,1]" valueReference="1181201" description="Gain of the triceps on θ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[2,2]" valueReference="1181202" description="Gain of the triceps on θ̇ of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[2,3]" valueReference="1181203" description="Gain of the triceps on Ft1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[2,4]" valueReference="1181204" description="Gain of the triceps on Ft2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[2,5]" valueReference="1181205" description="Gain of the triceps on l̇m1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[2,6]" valueReference="1181206" description="Gain of the triceps on l̇m2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[2,7]" valueReference="1181207" description="Gain of the triceps on a1 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[18].K[2,8]" valueReference="1181208" description="Gain of the triceps on a2 of the schedule's point 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].angle" valueReference="1190000" description="Angle of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].u_op[1]" valueReference="1190101" description="Holding excitation of the biceps of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].u_op[2]" valueReference="1190102" description="Holding excitation of the triceps of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K_integral[1]" valueReference="1190201" description="LQI gain Kξ of the biceps of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K_integral[2]" valueReference="1190202" description="LQI gain Kξ of the triceps of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].x_op[1]" valueReference="1190301" description="Operating state θ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].x_op[2]" valueReference="1190302" description="Operating state θ̇ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].x_op[3]" valueReference="1190303" description="Operating state Ft1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].x_op[4]" valueReference="1190304" description="Operating state Ft2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].x_op[5]" valueReference="1190305" description="Operating state l̇m1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].x_op[6]" valueReference="1190306" description="Operating state l̇m2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].x_op[7]" valueReference="1190307" description="Operating state a1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].x_op[8]" valueReference="1190308" description="Operating state a2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[1,1]" valueReference="1191101" description="Gain of the biceps on θ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[1,2]" valueReference="1191102" description="Gain of the biceps on θ̇ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[1,3]" valueReference="1191103" description="Gain of the biceps on Ft1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[1,4]" valueReference="1191104" description="Gain of the biceps on Ft2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[1,5]" valueReference="1191105" description="Gain of the biceps on l̇m1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[1,6]" valueReference="1191106" description="Gain of the biceps on l̇m2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[1,7]" valueReference="1191107" description="Gain of the biceps on a1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[1,8]" valueReference="1191108" description="Gain of the biceps on a2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[2,1]" valueReference="1191201" description="Gain of the triceps on θ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[2,2]" valueReference="1191202" description="Gain of the triceps on θ̇ of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[2,3]" valueReference="1191203" description="Gain of the triceps on Ft1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[2,4]" valueReference="1191204" description="Gain of the triceps on Ft2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[2,5]" valueReference="1191205" description="Gain of the triceps on l̇m1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[2,6]" valueReference="1191206" description="Gain of the triceps on l̇m2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[2,7]" valueReference="1191207" description="Gain of the triceps on a1 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[19].K[2,8]" valueReference="1191208" description="Gain of the triceps on a2 of the schedule's point 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].angle" valueReference="1200000" description="Angle of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].u_op[1]" valueReference="1200101" description="Holding excitation of the biceps of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].u_op[2]" valueReference="1200102" description="Holding excitation of the triceps of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K_integral[1]" valueReference="1200201" description="LQI gain Kξ of the biceps of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K_integral[2]" valueReference="1200202" description="LQI gain Kξ of the triceps of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].x_op[1]" valueReference="1200301" description="Operating state θ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].x_op[2]" valueReference="1200302" description="Operating state θ̇ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].x_op[3]" valueReference="1200303" description="Operating state Ft1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].x_op[4]" valueReference="1200304" description="Operating state Ft2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].x_op[5]" valueReference="1200305" description="Operating state l̇m1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].x_op[6]" valueReference="1200306" description="Operating state l̇m2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].x_op[7]" valueReference="1200307" description="Operating state a1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].x_op[8]" valueReference="1200308" description="Operating state a2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[1,1]" valueReference="1201101" description="Gain of the biceps on θ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[1,2]" valueReference="1201102" description="Gain of the biceps on θ̇ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[1,3]" valueReference="1201103" description="Gain of the biceps on Ft1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[1,4]" valueReference="1201104" description="Gain of the biceps on Ft2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[1,5]" valueReference="1201105" description="Gain of the biceps on l̇m1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[1,6]" valueReference="1201106" description="Gain of the biceps on l̇m2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[1,7]" valueReference="1201107" description="Gain of the biceps on a1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[1,8]" valueReference="1201108" description="Gain of the biceps on a2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[2,1]" valueReference="1201201" description="Gain of the triceps on θ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[2,2]" valueReference="1201202" description="Gain of the triceps on θ̇ of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[2,3]" valueReference="1201203" description="Gain of the triceps on Ft1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[2,4]" valueReference="1201204" description="Gain of the triceps on Ft2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[2,5]" valueReference="1201205" description="Gain of the triceps on l̇m1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[2,6]" valueReference="1201206" description="Gain of the triceps on l̇m2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[2,7]" valueReference="1201207" description="Gain of the triceps on a1 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[20].K[2,8]" valueReference="1201208" description="Gain of the triceps on a2 of the schedule's point 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].angle" valueReference="1210000" description="Angle of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].u_op[1]" valueReference="1210101" description="Holding excitation of the biceps of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].u_op[2]" valueReference="1210102" description="Holding excitation of the triceps of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K_integral[1]" valueReference="1210201" description="LQI gain Kξ of the biceps of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K_integral[2]" valueReference="1210202" description="LQI gain Kξ of the triceps of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].x_op[1]" valueReference="1210301" description="Operating state θ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].x_op[2]" valueReference="1210302" description="Operating state θ̇ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].x_op[3]" valueReference="1210303" description="Operating state Ft1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].x_op[4]" valueReference="1210304" description="Operating state Ft2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].x_op[5]" valueReference="1210305" description="Operating state l̇m1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].x_op[6]" valueReference="1210306" description="Operating state l̇m2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].x_op[7]" valueReference="1210307" description="Operating state a1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].x_op[8]" valueReference="1210308" description="Operating state a2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[1,1]" valueReference="1211101" description="Gain of the biceps on θ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[1,2]" valueReference="1211102" description="Gain of the biceps on θ̇ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[1,3]" valueReference="1211103" description="Gain of the biceps on Ft1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[1,4]" valueReference="1211104" description="Gain of the biceps on Ft2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[1,5]" valueReference="1211105" description="Gain of the biceps on l̇m1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[1,6]" valueReference="1211106" description="Gain of the biceps on l̇m2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[1,7]" valueReference="1211107" description="Gain of the biceps on a1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[1,8]" valueReference="1211108" description="Gain of the biceps on a2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[2,1]" valueReference="1211201" description="Gain of the triceps on θ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[2,2]" valueReference="1211202" description="Gain of the triceps on θ̇ of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[2,3]" valueReference="1211203" description="Gain of the triceps on Ft1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[2,4]" valueReference="1211204" description="Gain of the triceps on Ft2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[2,5]" valueReference="1211205" description="Gain of the triceps on l̇m1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[2,6]" valueReference="1211206" description="Gain of the triceps on l̇m2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[2,7]" valueReference="1211207" description="Gain of the triceps on a1 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[21].K[2,8]" valueReference="1211208" description="Gain of the triceps on a2 of the schedule's point 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].angle" valueReference="1220000" description="Angle of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].u_op[1]" valueReference="1220101" description="Holding excitation of the biceps of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].u_op[2]" valueReference="1220102" description="Holding excitation of the triceps of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K_integral[1]" valueReference="1220201" description="LQI gain Kξ of the biceps of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K_integral[2]" valueReference="1220202" description="LQI gain Kξ of the triceps of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].x_op[1]" valueReference="1220301" description="Operating state θ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].x_op[2]" valueReference="1220302" description="Operating state θ̇ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].x_op[3]" valueReference="1220303" description="Operating state Ft1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].x_op[4]" valueReference="1220304" description="Operating state Ft2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].x_op[5]" valueReference="1220305" description="Operating state l̇m1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].x_op[6]" valueReference="1220306" description="Operating state l̇m2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].x_op[7]" valueReference="1220307" description="Operating state a1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].x_op[8]" valueReference="1220308" description="Operating state a2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[1,1]" valueReference="1221101" description="Gain of the biceps on θ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[1,2]" valueReference="1221102" description="Gain of the biceps on θ̇ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[1,3]" valueReference="1221103" description="Gain of the biceps on Ft1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[1,4]" valueReference="1221104" description="Gain of the biceps on Ft2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[1,5]" valueReference="1221105" description="Gain of the biceps on l̇m1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[1,6]" valueReference="1221106" description="Gain of the biceps on l̇m2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[1,7]" valueReference="1221107" description="Gain of the biceps on a1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[1,8]" valueReference="1221108" description="Gain of the biceps on a2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[2,1]" valueReference="1221201" description="Gain of the triceps on θ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[2,2]" valueReference="1221202" description="Gain of the triceps on θ̇ of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[2,3]" valueReference="1221203" description="Gain of the triceps on Ft1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[2,4]" valueReference="1221204" description="Gain of the triceps on Ft2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[2,5]" valueReference="1221205" description="Gain of the triceps on l̇m1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[2,6]" valueReference="1221206" description="Gain of the triceps on l̇m2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[2,7]" valueReference="1221207" description="Gain of the triceps on a1 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[22].K[2,8]" valueReference="1221208" description="Gain of the triceps on a2 of the schedule's point 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].angle" valueReference="1230000" description="Angle of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].u_op[1]" valueReference="1230101" description="Holding excitation of the biceps of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].u_op[2]" valueReference="1230102" description="Holding excitation of the triceps of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K_integral[1]" valueReference="1230201" description="LQI gain Kξ of the biceps of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K_integral[2]" valueReference="1230202" description="LQI gain Kξ of the triceps of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].x_op[1]" valueReference="1230301" description="Operating state θ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].x_op[2]" valueReference="1230302" description="Operating state θ̇ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].x_op[3]" valueReference="1230303" description="Operating state Ft1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].x_op[4]" valueReference="1230304" description="Operating state Ft2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].x_op[5]" valueReference="1230305" description="Operating state l̇m1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].x_op[6]" valueReference="1230306" description="Operating state l̇m2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].x_op[7]" valueReference="1230307" description="Operating state a1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].x_op[8]" valueReference="1230308" description="Operating state a2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[1,1]" valueReference="1231101" description="Gain of the biceps on θ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[1,2]" valueReference="1231102" description="Gain of the biceps on θ̇ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[1,3]" valueReference="1231103" description="Gain of the biceps on Ft1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[1,4]" valueReference="1231104" description="Gain of the biceps on Ft2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[1,5]" valueReference="1231105" description="Gain of the biceps on l̇m1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[1,6]" valueReference="1231106" description="Gain of the biceps on l̇m2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[1,7]" valueReference="1231107" description="Gain of the biceps on a1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[1,8]" valueReference="1231108" description="Gain of the biceps on a2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[2,1]" valueReference="1231201" description="Gain of the triceps on θ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[2,2]" valueReference="1231202" description="Gain of the triceps on θ̇ of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[2,3]" valueReference="1231203" description="Gain of the triceps on Ft1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[2,4]" valueReference="1231204" description="Gain of the triceps on Ft2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[2,5]" valueReference="1231205" description="Gain of the triceps on l̇m1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[2,6]" valueReference="1231206" description="Gain of the triceps on l̇m2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[2,7]" valueReference="1231207" description="Gain of the triceps on a1 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[23].K[2,8]" valueReference="1231208" description="Gain of the triceps on a2 of the schedule's point 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].angle" valueReference="1240000" description="Angle of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].u_op[1]" valueReference="1240101" description="Holding excitation of the biceps of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].u_op[2]" valueReference="1240102" description="Holding excitation of the triceps of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K_integral[1]" valueReference="1240201" description="LQI gain Kξ of the biceps of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K_integral[2]" valueReference="1240202" description="LQI gain Kξ of the triceps of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].x_op[1]" valueReference="1240301" description="Operating state θ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].x_op[2]" valueReference="1240302" description="Operating state θ̇ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].x_op[3]" valueReference="1240303" description="Operating state Ft1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].x_op[4]" valueReference="1240304" description="Operating state Ft2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].x_op[5]" valueReference="1240305" description="Operating state l̇m1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].x_op[6]" valueReference="1240306" description="Operating state l̇m2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].x_op[7]" valueReference="1240307" description="Operating state a1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].x_op[8]" valueReference="1240308" description="Operating state a2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[1,1]" valueReference="1241101" description="Gain of the biceps on θ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[1,2]" valueReference="1241102" description="Gain of the biceps on θ̇ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[1,3]" valueReference="1241103" description="Gain of the biceps on Ft1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[1,4]" valueReference="1241104" description="Gain of the biceps on Ft2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[1,5]" valueReference="1241105" description="Gain of the biceps on l̇m1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[1,6]" valueReference="1241106" description="Gain of the biceps on l̇m2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[1,7]" valueReference="1241107" description="Gain of the biceps on a1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[1,8]" valueReference="1241108" description="Gain of the biceps on a2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[2,1]" valueReference="1241201" description="Gain of the triceps on θ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[2,2]" valueReference="1241202" description="Gain of the triceps on θ̇ of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[2,3]" valueReference="1241203" description="Gain of the triceps on Ft1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[2,4]" valueReference="1241204" description="Gain of the triceps on Ft2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[2,5]" valueReference="1241205" description="Gain of the triceps on l̇m1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[2,6]" valueReference="1241206" description="Gain of the triceps on l̇m2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[2,7]" valueReference="1241207" description="Gain of the triceps on a1 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[24].K[2,8]" valueReference="1241208" description="Gain of the triceps on a2 of the schedule's point 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].angle" valueReference="1250000" description="Angle of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].u_op[1]" valueReference="1250101" description="Holding excitation of the biceps of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].u_op[2]" valueReference="1250102" description="Holding excitation of the triceps of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K_integral[1]" valueReference="1250201" description="LQI gain Kξ of the biceps of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K_integral[2]" valueReference="1250202" description="LQI gain Kξ of the triceps of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].x_op[1]" valueReference="1250301" description="Operating state θ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].x_op[2]" valueReference="1250302" description="Operating state θ̇ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].x_op[3]" valueReference="1250303" description="Operating state Ft1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].x_op[4]" valueReference="1250304" description="Operating state Ft2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].x_op[5]" valueReference="1250305" description="Operating state l̇m1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].x_op[6]" valueReference="1250306" description="Operating state l̇m2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].x_op[7]" valueReference="1250307" description="Operating state a1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].x_op[8]" valueReference="1250308" description="Operating state a2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[1,1]" valueReference="1251101" description="Gain of the biceps on θ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[1,2]" valueReference="1251102" description="Gain of the biceps on θ̇ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[1,3]" valueReference="1251103" description="Gain of the biceps on Ft1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[1,4]" valueReference="1251104" description="Gain of the biceps on Ft2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[1,5]" valueReference="1251105" description="Gain of the biceps on l̇m1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[1,6]" valueReference="1251106" description="Gain of the biceps on l̇m2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[1,7]" valueReference="1251107" description="Gain of the biceps on a1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[1,8]" valueReference="1251108" description="Gain of the biceps on a2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[2,1]" valueReference="1251201" description="Gain of the triceps on θ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[2,2]" valueReference="1251202" description="Gain of the triceps on θ̇ of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[2,3]" valueReference="1251203" description="Gain of the triceps on Ft1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[2,4]" valueReference="1251204" description="Gain of the triceps on Ft2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[2,5]" valueReference="1251205" description="Gain of the triceps on l̇m1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[2,6]" valueReference="1251206" description="Gain of the triceps on l̇m2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[2,7]" valueReference="1251207" description="Gain of the triceps on a1 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[25].K[2,8]" valueReference="1251208" description="Gain of the triceps on a2 of the schedule's point 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].angle" valueReference="1260000" description="Angle of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].u_op[1]" valueReference="1260101" description="Holding excitation of the biceps of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].u_op[2]" valueReference="1260102" description="Holding excitation of the triceps of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K_integral[1]" valueReference="1260201" description="LQI gain Kξ of the biceps of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K_integral[2]" valueReference="1260202" description="LQI gain Kξ of the triceps of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].x_op[1]" valueReference="1260301" description="Operating state θ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].x_op[2]" valueReference="1260302" description="Operating state θ̇ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].x_op[3]" valueReference="1260303" description="Operating state Ft1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].x_op[4]" valueReference="1260304" description="Operating state Ft2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].x_op[5]" valueReference="1260305" description="Operating state l̇m1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].x_op[6]" valueReference="1260306" description="Operating state l̇m2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].x_op[7]" valueReference="1260307" description="Operating state a1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].x_op[8]" valueReference="1260308" description="Operating state a2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[1,1]" valueReference="1261101" description="Gain of the biceps on θ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[1,2]" valueReference="1261102" description="Gain of the biceps on θ̇ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[1,3]" valueReference="1261103" description="Gain of the biceps on Ft1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[1,4]" valueReference="1261104" description="Gain of the biceps on Ft2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[1,5]" valueReference="1261105" description="Gain of the biceps on l̇m1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[1,6]" valueReference="1261106" description="Gain of the biceps on l̇m2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[1,7]" valueReference="1261107" description="Gain of the biceps on a1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[1,8]" valueReference="1261108" description="Gain of the biceps on a2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[2,1]" valueReference="1261201" description="Gain of the triceps on θ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[2,2]" valueReference="1261202" description="Gain of the triceps on θ̇ of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[2,3]" valueReference="1261203" description="Gain of the triceps on Ft1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[2,4]" valueReference="1261204" description="Gain of the triceps on Ft2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[2,5]" valueReference="1261205" description="Gain of the triceps on l̇m1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[2,6]" valueReference="1261206" description="Gain of the triceps on l̇m2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[2,7]" valueReference="1261207" description="Gain of the triceps on a1 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[26].K[2,8]" valueReference="1261208" description="Gain of the triceps on a2 of the schedule's point 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].angle" valueReference="1270000" description="Angle of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].u_op[1]" valueReference="1270101" description="Holding excitation of the biceps of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].u_op[2]" valueReference="1270102" description="Holding excitation of the triceps of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K_integral[1]" valueReference="1270201" description="LQI gain Kξ of the biceps of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K_integral[2]" valueReference="1270202" description="LQI gain Kξ of the triceps of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].x_op[1]" valueReference="1270301" description="Operating state θ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].x_op[2]" valueReference="1270302" description="Operating state θ̇ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].x_op[3]" valueReference="1270303" description="Operating state Ft1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].x_op[4]" valueReference="1270304" description="Operating state Ft2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].x_op[5]" valueReference="1270305" description="Operating state l̇m1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].x_op[6]" valueReference="1270306" description="Operating state l̇m2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].x_op[7]" valueReference="1270307" description="Operating state a1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].x_op[8]" valueReference="1270308" description="Operating state a2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[1,1]" valueReference="1271101" description="Gain of the biceps on θ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[1,2]" valueReference="1271102" description="Gain of the biceps on θ̇ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[1,3]" valueReference="1271103" description="Gain of the biceps on Ft1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[1,4]" valueReference="1271104" description="Gain of the biceps on Ft2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[1,5]" valueReference="1271105" description="Gain of the biceps on l̇m1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[1,6]" valueReference="1271106" description="Gain of the biceps on l̇m2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[1,7]" valueReference="1271107" description="Gain of the biceps on a1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[1,8]" valueReference="1271108" description="Gain of the biceps on a2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[2,1]" valueReference="1271201" description="Gain of the triceps on θ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[2,2]" valueReference="1271202" description="Gain of the triceps on θ̇ of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[2,3]" valueReference="1271203" description="Gain of the triceps on Ft1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[2,4]" valueReference="1271204" description="Gain of the triceps on Ft2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[2,5]" valueReference="1271205" description="Gain of the triceps on l̇m1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[2,6]" valueReference="1271206" description="Gain of the triceps on l̇m2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[2,7]" valueReference="1271207" description="Gain of the triceps on a1 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[27].K[2,8]" valueReference="1271208" description="Gain of the triceps on a2 of the schedule's point 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].angle" valueReference="1280000" description="Angle of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].u_op[1]" valueReference="1280101" description="Holding excitation of the biceps of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].u_op[2]" valueReference="1280102" description="Holding excitation of the triceps of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K_integral[1]" valueReference="1280201" description="LQI gain Kξ of the biceps of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K_integral[2]" valueReference="1280202" description="LQI gain Kξ of the triceps of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].x_op[1]" valueReference="1280301" description="Operating state θ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].x_op[2]" valueReference="1280302" description="Operating state θ̇ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].x_op[3]" valueReference="1280303" description="Operating state Ft1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].x_op[4]" valueReference="1280304" description="Operating state Ft2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].x_op[5]" valueReference="1280305" description="Operating state l̇m1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].x_op[6]" valueReference="1280306" description="Operating state l̇m2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].x_op[7]" valueReference="1280307" description="Operating state a1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].x_op[8]" valueReference="1280308" description="Operating state a2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[1,1]" valueReference="1281101" description="Gain of the biceps on θ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[1,2]" valueReference="1281102" description="Gain of the biceps on θ̇ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[1,3]" valueReference="1281103" description="Gain of the biceps on Ft1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[1,4]" valueReference="1281104" description="Gain of the biceps on Ft2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[1,5]" valueReference="1281105" description="Gain of the biceps on l̇m1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[1,6]" valueReference="1281106" description="Gain of the biceps on l̇m2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[1,7]" valueReference="1281107" description="Gain of the biceps on a1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[1,8]" valueReference="1281108" description="Gain of the biceps on a2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[2,1]" valueReference="1281201" description="Gain of the triceps on θ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[2,2]" valueReference="1281202" description="Gain of the triceps on θ̇ of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[2,3]" valueReference="1281203" description="Gain of the triceps on Ft1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[2,4]" valueReference="1281204" description="Gain of the triceps on Ft2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[2,5]" valueReference="1281205" description="Gain of the triceps on l̇m1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[2,6]" valueReference="1281206" description="Gain of the triceps on l̇m2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[2,7]" valueReference="1281207" description="Gain of the triceps on a1 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[28].K[2,8]" valueReference="1281208" description="Gain of the triceps on a2 of the schedule's point 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].angle" valueReference="1290000" description="Angle of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].u_op[1]" valueReference="1290101" description="Holding excitation of the biceps of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].u_op[2]" valueReference="1290102" description="Holding excitation of the triceps of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K_integral[1]" valueReference="1290201" description="LQI gain Kξ of the biceps of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K_integral[2]" valueReference="1290202" description="LQI gain Kξ of the triceps of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].x_op[1]" valueReference="1290301" description="Operating state θ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].x_op[2]" valueReference="1290302" description="Operating state θ̇ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].x_op[3]" valueReference="1290303" description="Operating state Ft1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].x_op[4]" valueReference="1290304" description="Operating state Ft2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].x_op[5]" valueReference="1290305" description="Operating state l̇m1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].x_op[6]" valueReference="1290306" description="Operating state l̇m2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].x_op[7]" valueReference="1290307" description="Operating state a1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].x_op[8]" valueReference="1290308" description="Operating state a2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[1,1]" valueReference="1291101" description="Gain of the biceps on θ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[1,2]" valueReference="1291102" description="Gain of the biceps on θ̇ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[1,3]" valueReference="1291103" description="Gain of the biceps on Ft1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[1,4]" valueReference="1291104" description="Gain of the biceps on Ft2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[1,5]" valueReference="1291105" description="Gain of the biceps on l̇m1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[1,6]" valueReference="1291106" description="Gain of the biceps on l̇m2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[1,7]" valueReference="1291107" description="Gain of the biceps on a1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[1,8]" valueReference="1291108" description="Gain of the biceps on a2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[2,1]" valueReference="1291201" description="Gain of the triceps on θ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[2,2]" valueReference="1291202" description="Gain of the triceps on θ̇ of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[2,3]" valueReference="1291203" description="Gain of the triceps on Ft1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[2,4]" valueReference="1291204" description="Gain of the triceps on Ft2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[2,5]" valueReference="1291205" description="Gain of the triceps on l̇m1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[2,6]" valueReference="1291206" description="Gain of the triceps on l̇m2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[2,7]" valueReference="1291207" description="Gain of the triceps on a1 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[29].K[2,8]" valueReference="1291208" description="Gain of the triceps on a2 of the schedule's point 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].angle" valueReference="1300000" description="Angle of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].u_op[1]" valueReference="1300101" description="Holding excitation of the biceps of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].u_op[2]" valueReference="1300102" description="Holding excitation of the triceps of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K_integral[1]" valueReference="1300201" description="LQI gain Kξ of the biceps of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K_integral[2]" valueReference="1300202" description="LQI gain Kξ of the triceps of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].x_op[1]" valueReference="1300301" description="Operating state θ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].x_op[2]" valueReference="1300302" description="Operating state θ̇ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].x_op[3]" valueReference="1300303" description="Operating state Ft1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].x_op[4]" valueReference="1300304" description="Operating state Ft2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].x_op[5]" valueReference="1300305" description="Operating state l̇m1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].x_op[6]" valueReference="1300306" description="Operating state l̇m2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].x_op[7]" valueReference="1300307" description="Operating state a1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].x_op[8]" valueReference="1300308" description="Operating state a2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[1,1]" valueReference="1301101" description="Gain of the biceps on θ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[1,2]" valueReference="1301102" description="Gain of the biceps on θ̇ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[1,3]" valueReference="1301103" description="Gain of the biceps on Ft1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[1,4]" valueReference="1301104" description="Gain of the biceps on Ft2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[1,5]" valueReference="1301105" description="Gain of the biceps on l̇m1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[1,6]" valueReference="1301106" description="Gain of the biceps on l̇m2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[1,7]" valueReference="1301107" description="Gain of the biceps on a1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[1,8]" valueReference="1301108" description="Gain of the biceps on a2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[2,1]" valueReference="1301201" description="Gain of the triceps on θ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[2,2]" valueReference="1301202" description="Gain of the triceps on θ̇ of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[2,3]" valueReference="1301203" description="Gain of the triceps on Ft1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[2,4]" valueReference="1301204" description="Gain of the triceps on Ft2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[2,5]" valueReference="1301205" description="Gain of the triceps on l̇m1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[2,6]" valueReference="1301206" description="Gain of the triceps on l̇m2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[2,7]" valueReference="1301207" description="Gain of the triceps on a1 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[30].K[2,8]" valueReference="1301208" description="Gain of the triceps on a2 of the schedule's point 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].angle" valueReference="1310000" description="Angle of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].u_op[1]" valueReference="1310101" description="Holding excitation of the biceps of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].u_op[2]" valueReference="1310102" description="Holding excitation of the triceps of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K_integral[1]" valueReference="1310201" description="LQI gain Kξ of the biceps of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K_integral[2]" valueReference="1310202" description="LQI gain Kξ of the triceps of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].x_op[1]" valueReference="1310301" description="Operating state θ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].x_op[2]" valueReference="1310302" description="Operating state θ̇ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].x_op[3]" valueReference="1310303" description="Operating state Ft1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].x_op[4]" valueReference="1310304" description="Operating state Ft2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].x_op[5]" valueReference="1310305" description="Operating state l̇m1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].x_op[6]" valueReference="1310306" description="Operating state l̇m2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].x_op[7]" valueReference="1310307" description="Operating state a1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].x_op[8]" valueReference="1310308" description="Operating state a2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[1,1]" valueReference="1311101" description="Gain of the biceps on θ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[1,2]" valueReference="1311102" description="Gain of the biceps on θ̇ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[1,3]" valueReference="1311103" description="Gain of the biceps on Ft1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[1,4]" valueReference="1311104" description="Gain of the biceps on Ft2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[1,5]" valueReference="1311105" description="Gain of the biceps on l̇m1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[1,6]" valueReference="1311106" description="Gain of the biceps on l̇m2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[1,7]" valueReference="1311107" description="Gain of the biceps on a1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[1,8]" valueReference="1311108" description="Gain of the biceps on a2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[2,1]" valueReference="1311201" description="Gain of the triceps on θ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[2,2]" valueReference="1311202" description="Gain of the triceps on θ̇ of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[2,3]" valueReference="1311203" description="Gain of the triceps on Ft1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[2,4]" valueReference="1311204" description="Gain of the triceps on Ft2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[2,5]" valueReference="1311205" description="Gain of the triceps on l̇m1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[2,6]" valueReference="1311206" description="Gain of the triceps on l̇m2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[2,7]" valueReference="1311207" description="Gain of the triceps on a1 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[31].K[2,8]" valueReference="1311208" description="Gain of the triceps on a2 of the schedule's point 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].angle" valueReference="1320000" description="Angle of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].u_op[1]" valueReference="1320101" description="Holding excitation of the biceps of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].u_op[2]" valueReference="1320102" description="Holding excitation of the triceps of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K_integral[1]" valueReference="1320201" description="LQI gain Kξ of the biceps of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K_integral[2]" valueReference="1320202" description="LQI gain Kξ of the triceps of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].x_op[1]" valueReference="1320301" description="Operating state θ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].x_op[2]" valueReference="1320302" description="Operating state θ̇ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].x_op[3]" valueReference="1320303" description="Operating state Ft1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].x_op[4]" valueReference="1320304" description="Operating state Ft2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].x_op[5]" valueReference="1320305" description="Operating state l̇m1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].x_op[6]" valueReference="1320306" description="Operating state l̇m2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].x_op[7]" valueReference="1320307" description="Operating state a1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].x_op[8]" valueReference="1320308" description="Operating state a2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[1,1]" valueReference="1321101" description="Gain of the biceps on θ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[1,2]" valueReference="1321102" description="Gain of the biceps on θ̇ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[1,3]" valueReference="1321103" description="Gain of the biceps on Ft1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[1,4]" valueReference="1321104" description="Gain of the biceps on Ft2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[1,5]" valueReference="1321105" description="Gain of the biceps on l̇m1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[1,6]" valueReference="1321106" description="Gain of the biceps on l̇m2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[1,7]" valueReference="1321107" description="Gain of the biceps on a1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[1,8]" valueReference="1321108" description="Gain of the biceps on a2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[2,1]" valueReference="1321201" description="Gain of the triceps on θ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[2,2]" valueReference="1321202" description="Gain of the triceps on θ̇ of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[2,3]" valueReference="1321203" description="Gain of the triceps on Ft1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[2,4]" valueReference="1321204" description="Gain of the triceps on Ft2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[2,5]" valueReference="1321205" description="Gain of the triceps on l̇m1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[2,6]" valueReference="1321206" description="Gain of the triceps on l̇m2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[2,7]" valueReference="1321207" description="Gain of the triceps on a1 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[32].K[2,8]" valueReference="1321208" description="Gain of the triceps on a2 of the schedule's point 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].angle" valueReference="1330000" description="Angle of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].u_op[1]" valueReference="1330101" description="Holding excitation of the biceps of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].u_op[2]" valueReference="1330102" description="Holding excitation of the triceps of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K_integral[1]" valueReference="1330201" description="LQI gain Kξ of the biceps of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K_integral[2]" valueReference="1330202" description="LQI gain Kξ of the triceps of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].x_op[1]" valueReference="1330301" description="Operating state θ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].x_op[2]" valueReference="1330302" description="Operating state θ̇ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].x_op[3]" valueReference="1330303" description="Operating state Ft1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].x_op[4]" valueReference="1330304" description="Operating state Ft2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].x_op[5]" valueReference="1330305" description="Operating state l̇m1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].x_op[6]" valueReference="1330306" description="Operating state l̇m2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].x_op[7]" valueReference="1330307" description="Operating state a1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].x_op[8]" valueReference="1330308" description="Operating state a2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[1,1]" valueReference="1331101" description="Gain of the biceps on θ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[1,2]" valueReference="1331102" description="Gain of the biceps on θ̇ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[1,3]" valueReference="1331103" description="Gain of the biceps on Ft1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[1,4]" valueReference="1331104" description="Gain of the biceps on Ft2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[1,5]" valueReference="1331105" description="Gain of the biceps on l̇m1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[1,6]" valueReference="1331106" description="Gain of the biceps on l̇m2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[1,7]" valueReference="1331107" description="Gain of the biceps on a1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[1,8]" valueReference="1331108" description="Gain of the biceps on a2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[2,1]" valueReference="1331201" description="Gain of the triceps on θ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[2,2]" valueReference="1331202" description="Gain of the triceps on θ̇ of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[2,3]" valueReference="1331203" description="Gain of the triceps on Ft1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[2,4]" valueReference="1331204" description="Gain of the triceps on Ft2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[2,5]" valueReference="1331205" description="Gain of the triceps on l̇m1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[2,6]" valueReference="1331206" description="Gain of the triceps on l̇m2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[2,7]" valueReference="1331207" description="Gain of the triceps on a1 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[33].K[2,8]" valueReference="1331208" description="Gain of the triceps on a2 of the schedule's point 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].angle" valueReference="1340000" description="Angle of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].u_op[1]" valueReference="1340101" description="Holding excitation of the biceps of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].u_op[2]" valueReference="1340102" description="Holding excitation of the triceps of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K_integral[1]" valueReference="1340201" description="LQI gain Kξ of the biceps of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K_integral[2]" valueReference="1340202" description="LQI gain Kξ of the triceps of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].x_op[1]" valueReference="1340301" description="Operating state θ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].x_op[2]" valueReference="1340302" description="Operating state θ̇ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].x_op[3]" valueReference="1340303" description="Operating state Ft1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].x_op[4]" valueReference="1340304" description="Operating state Ft2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].x_op[5]" valueReference="1340305" description="Operating state l̇m1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].x_op[6]" valueReference="1340306" description="Operating state l̇m2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].x_op[7]" valueReference="1340307" description="Operating state a1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].x_op[8]" valueReference="1340308" description="Operating state a2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[1,1]" valueReference="1341101" description="Gain of the biceps on θ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[1,2]" valueReference="1341102" description="Gain of the biceps on θ̇ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[1,3]" valueReference="1341103" description="Gain of the biceps on Ft1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[1,4]" valueReference="1341104" description="Gain of the biceps on Ft2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[1,5]" valueReference="1341105" description="Gain of the biceps on l̇m1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[1,6]" valueReference="1341106" description="Gain of the biceps on l̇m2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[1,7]" valueReference="1341107" description="Gain of the biceps on a1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[1,8]" valueReference="1341108" description="Gain of the biceps on a2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[2,1]" valueReference="1341201" description="Gain of the triceps on θ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[2,2]" valueReference="1341202" description="Gain of the triceps on θ̇ of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[2,3]" valueReference="1341203" description="Gain of the triceps on Ft1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[2,4]" valueReference="1341204" description="Gain of the triceps on Ft2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[2,5]" valueReference="1341205" description="Gain of the triceps on l̇m1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[2,6]" valueReference="1341206" description="Gain of the triceps on l̇m2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[2,7]" valueReference="1341207" description="Gain of the triceps on a1 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[34].K[2,8]" valueReference="1341208" description="Gain of the triceps on a2 of the schedule's point 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].angle" valueReference="1350000" description="Angle of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].u_op[1]" valueReference="1350101" description="Holding excitation of the biceps of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].u_op[2]" valueReference="1350102" description="Holding excitation of the triceps of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K_integral[1]" valueReference="1350201" description="LQI gain Kξ of the biceps of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K_integral[2]" valueReference="1350202" description="LQI gain Kξ of the triceps of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].x_op[1]" valueReference="1350301" description="Operating state θ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].x_op[2]" valueReference="1350302" description="Operating state θ̇ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].x_op[3]" valueReference="1350303" description="Operating state Ft1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].x_op[4]" valueReference="1350304" description="Operating state Ft2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].x_op[5]" valueReference="1350305" description="Operating state l̇m1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].x_op[6]" valueReference="1350306" description="Operating state l̇m2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].x_op[7]" valueReference="1350307" description="Operating state a1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].x_op[8]" valueReference="1350308" description="Operating state a2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[1,1]" valueReference="1351101" description="Gain of the biceps on θ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[1,2]" valueReference="1351102" description="Gain of the biceps on θ̇ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[1,3]" valueReference="1351103" description="Gain of the biceps on Ft1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[1,4]" valueReference="1351104" description="Gain of the biceps on Ft2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[1,5]" valueReference="1351105" description="Gain of the biceps on l̇m1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[1,6]" valueReference="1351106" description="Gain of the biceps on l̇m2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[1,7]" valueReference="1351107" description="Gain of the biceps on a1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[1,8]" valueReference="1351108" description="Gain of the biceps on a2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[2,1]" valueReference="1351201" description="Gain of the triceps on θ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[2,2]" valueReference="1351202" description="Gain of the triceps on θ̇ of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[2,3]" valueReference="1351203" description="Gain of the triceps on Ft1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[2,4]" valueReference="1351204" description="Gain of the triceps on Ft2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[2,5]" valueReference="1351205" description="Gain of the triceps on l̇m1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[2,6]" valueReference="1351206" description="Gain of the triceps on l̇m2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[2,7]" valueReference="1351207" description="Gain of the triceps on a1 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[35].K[2,8]" valueReference="1351208" description="Gain of the triceps on a2 of the schedule's point 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].angle" valueReference="1360000" description="Angle of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].u_op[1]" valueReference="1360101" description="Holding excitation of the biceps of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].u_op[2]" valueReference="1360102" description="Holding excitation of the triceps of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K_integral[1]" valueReference="1360201" description="LQI gain Kξ of the biceps of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K_integral[2]" valueReference="1360202" description="LQI gain Kξ of the triceps of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].x_op[1]" valueReference="1360301" description="Operating state θ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].x_op[2]" valueReference="1360302" description="Operating state θ̇ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].x_op[3]" valueReference="1360303" description="Operating state Ft1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].x_op[4]" valueReference="1360304" description="Operating state Ft2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].x_op[5]" valueReference="1360305" description="Operating state l̇m1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].x_op[6]" valueReference="1360306" description="Operating state l̇m2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].x_op[7]" valueReference="1360307" description="Operating state a1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].x_op[8]" valueReference="1360308" description="Operating state a2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[1,1]" valueReference="1361101" description="Gain of the biceps on θ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[1,2]" valueReference="1361102" description="Gain of the biceps on θ̇ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[1,3]" valueReference="1361103" description="Gain of the biceps on Ft1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[1,4]" valueReference="1361104" description="Gain of the biceps on Ft2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[1,5]" valueReference="1361105" description="Gain of the biceps on l̇m1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[1,6]" valueReference="1361106" description="Gain of the biceps on l̇m2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[1,7]" valueReference="1361107" description="Gain of the biceps on a1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[1,8]" valueReference="1361108" description="Gain of the biceps on a2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[2,1]" valueReference="1361201" description="Gain of the triceps on θ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[2,2]" valueReference="1361202" description="Gain of the triceps on θ̇ of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[2,3]" valueReference="1361203" description="Gain of the triceps on Ft1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[2,4]" valueReference="1361204" description="Gain of the triceps on Ft2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[2,5]" valueReference="1361205" description="Gain of the triceps on l̇m1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[2,6]" valueReference="1361206" description="Gain of the triceps on l̇m2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[2,7]" valueReference="1361207" description="Gain of the triceps on a1 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[36].K[2,8]" valueReference="1361208" description="Gain of the triceps on a2 of the schedule's point 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].angle" valueReference="1370000" description="Angle of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].u_op[1]" valueReference="1370101" description="Holding excitation of the biceps of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].u_op[2]" valueReference="1370102" description="Holding excitation of the triceps of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K_integral[1]" valueReference="1370201" description="LQI gain Kξ of the biceps of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K_integral[2]" valueReference="1370202" description="LQI gain Kξ of the triceps of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].x_op[1]" valueReference="1370301" description="Operating state θ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].x_op[2]" valueReference="1370302" description="Operating state θ̇ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].x_op[3]" valueReference="1370303" description="Operating state Ft1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].x_op[4]" valueReference="1370304" description="Operating state Ft2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].x_op[5]" valueReference="1370305" description="Operating state l̇m1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].x_op[6]" valueReference="1370306" description="Operating state l̇m2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].x_op[7]" valueReference="1370307" description="Operating state a1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].x_op[8]" valueReference="1370308" description="Operating state a2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[1,1]" valueReference="1371101" description="Gain of the biceps on θ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[1,2]" valueReference="1371102" description="Gain of the biceps on θ̇ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[1,3]" valueReference="1371103" description="Gain of the biceps on Ft1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[1,4]" valueReference="1371104" description="Gain of the biceps on Ft2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[1,5]" valueReference="1371105" description="Gain of the biceps on l̇m1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[1,6]" valueReference="1371106" description="Gain of the biceps on l̇m2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[1,7]" valueReference="1371107" description="Gain of the biceps on a1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[1,8]" valueReference="1371108" description="Gain of the biceps on a2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[2,1]" valueReference="1371201" description="Gain of the triceps on θ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[2,2]" valueReference="1371202" description="Gain of the triceps on θ̇ of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[2,3]" valueReference="1371203" description="Gain of the triceps on Ft1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[2,4]" valueReference="1371204" description="Gain of the triceps on Ft2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[2,5]" valueReference="1371205" description="Gain of the triceps on l̇m1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[2,6]" valueReference="1371206" description="Gain of the triceps on l̇m2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[2,7]" valueReference="1371207" description="Gain of the triceps on a1 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[37].K[2,8]" valueReference="1371208" description="Gain of the triceps on a2 of the schedule's point 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].angle" valueReference="1380000" description="Angle of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].u_op[1]" valueReference="1380101" description="Holding excitation of the biceps of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].u_op[2]" valueReference="1380102" description="Holding excitation of the triceps of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K_integral[1]" valueReference="1380201" description="LQI gain Kξ of the biceps of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K_integral[2]" valueReference="1380202" description="LQI gain Kξ of the triceps of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].x_op[1]" valueReference="1380301" description="Operating state θ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].x_op[2]" valueReference="1380302" description="Operating state θ̇ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].x_op[3]" valueReference="1380303" description="Operating state Ft1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].x_op[4]" valueReference="1380304" description="Operating state Ft2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].x_op[5]" valueReference="1380305" description="Operating state l̇m1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].x_op[6]" valueReference="1380306" description="Operating state l̇m2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].x_op[7]" valueReference="1380307" description="Operating state a1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].x_op[8]" valueReference="1380308" description="Operating state a2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[1,1]" valueReference="1381101" description="Gain of the biceps on θ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[1,2]" valueReference="1381102" description="Gain of the biceps on θ̇ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[1,3]" valueReference="1381103" description="Gain of the biceps on Ft1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[1,4]" valueReference="1381104" description="Gain of the biceps on Ft2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[1,5]" valueReference="1381105" description="Gain of the biceps on l̇m1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[1,6]" valueReference="1381106" description="Gain of the biceps on l̇m2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[1,7]" valueReference="1381107" description="Gain of the biceps on a1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[1,8]" valueReference="1381108" description="Gain of the biceps on a2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[2,1]" valueReference="1381201" description="Gain of the triceps on θ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[2,2]" valueReference="1381202" description="Gain of the triceps on θ̇ of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[2,3]" valueReference="1381203" description="Gain of the triceps on Ft1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[2,4]" valueReference="1381204" description="Gain of the triceps on Ft2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[2,5]" valueReference="1381205" description="Gain of the triceps on l̇m1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[2,6]" valueReference="1381206" description="Gain of the triceps on l̇m2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[2,7]" valueReference="1381207" description="Gain of the triceps on a1 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[38].K[2,8]" valueReference="1381208" description="Gain of the triceps on a2 of the schedule's point 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].angle" valueReference="1390000" description="Angle of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].u_op[1]" valueReference="1390101" description="Holding excitation of the biceps of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].u_op[2]" valueReference="1390102" description="Holding excitation of the triceps of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K_integral[1]" valueReference="1390201" description="LQI gain Kξ of the biceps of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K_integral[2]" valueReference="1390202" description="LQI gain Kξ of the triceps of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].x_op[1]" valueReference="1390301" description="Operating state θ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].x_op[2]" valueReference="1390302" description="Operating state θ̇ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].x_op[3]" valueReference="1390303" description="Operating state Ft1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].x_op[4]" valueReference="1390304" description="Operating state Ft2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].x_op[5]" valueReference="1390305" description="Operating state l̇m1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].x_op[6]" valueReference="1390306" description="Operating state l̇m2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].x_op[7]" valueReference="1390307" description="Operating state a1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].x_op[8]" valueReference="1390308" description="Operating state a2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[1,1]" valueReference="1391101" description="Gain of the biceps on θ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[1,2]" valueReference="1391102" description="Gain of the biceps on θ̇ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[1,3]" valueReference="1391103" description="Gain of the biceps on Ft1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[1,4]" valueReference="1391104" description="Gain of the biceps on Ft2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[1,5]" valueReference="1391105" description="Gain of the biceps on l̇m1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[1,6]" valueReference="1391106" description="Gain of the biceps on l̇m2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[1,7]" valueReference="1391107" description="Gain of the biceps on a1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[1,8]" valueReference="1391108" description="Gain of the biceps on a2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[2,1]" valueReference="1391201" description="Gain of the triceps on θ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[2,2]" valueReference="1391202" description="Gain of the triceps on θ̇ of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[2,3]" valueReference="1391203" description="Gain of the triceps on Ft1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[2,4]" valueReference="1391204" description="Gain of the triceps on Ft2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[2,5]" valueReference="1391205" description="Gain of the triceps on l̇m1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[2,6]" valueReference="1391206" description="Gain of the triceps on l̇m2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[2,7]" valueReference="1391207" description="Gain of the triceps on a1 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[39].K[2,8]" valueReference="1391208" description="Gain of the triceps on a2 of the schedule's point 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].angle" valueReference="1400000" description="Angle of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].u_op[1]" valueReference="1400101" description="Holding excitation of the biceps of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].u_op[2]" valueReference="1400102" description="Holding excitation of the triceps of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K_integral[1]" valueReference="1400201" description="LQI gain Kξ of the biceps of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K_integral[2]" valueReference="1400202" description="LQI gain Kξ of the triceps of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].x_op[1]" valueReference="1400301" description="Operating state θ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].x_op[2]" valueReference="1400302" description="Operating state θ̇ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].x_op[3]" valueReference="1400303" description="Operating state Ft1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].x_op[4]" valueReference="1400304" description="Operating state Ft2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].x_op[5]" valueReference="1400305" description="Operating state l̇m1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].x_op[6]" valueReference="1400306" description="Operating state l̇m2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].x_op[7]" valueReference="1400307" description="Operating state a1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].x_op[8]" valueReference="1400308" description="Operating state a2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[1,1]" valueReference="1401101" description="Gain of the biceps on θ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[1,2]" valueReference="1401102" description="Gain of the biceps on θ̇ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[1,3]" valueReference="1401103" description="Gain of the biceps on Ft1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[1,4]" valueReference="1401104" description="Gain of the biceps on Ft2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[1,5]" valueReference="1401105" description="Gain of the biceps on l̇m1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[1,6]" valueReference="1401106" description="Gain of the biceps on l̇m2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[1,7]" valueReference="1401107" description="Gain of the biceps on a1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[1,8]" valueReference="1401108" description="Gain of the biceps on a2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[2,1]" valueReference="1401201" description="Gain of the triceps on θ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[2,2]" valueReference="1401202" description="Gain of the triceps on θ̇ of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[2,3]" valueReference="1401203" description="Gain of the triceps on Ft1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[2,4]" valueReference="1401204" description="Gain of the triceps on Ft2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[2,5]" valueReference="1401205" description="Gain of the triceps on l̇m1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[2,6]" valueReference="1401206" description="Gain of the triceps on l̇m2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[2,7]" valueReference="1401207" description="Gain of the triceps on a1 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[40].K[2,8]" valueReference="1401208" description="Gain of the triceps on a2 of the schedule's point 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].angle" valueReference="1410000" description="Angle of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].u_op[1]" valueReference="1410101" description="Holding excitation of the biceps of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].u_op[2]" valueReference="1410102" description="Holding excitation of the triceps of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K_integral[1]" valueReference="1410201" description="LQI gain Kξ of the biceps of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K_integral[2]" valueReference="1410202" description="LQI gain Kξ of the triceps of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].x_op[1]" valueReference="1410301" description="Operating state θ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].x_op[2]" valueReference="1410302" description="Operating state θ̇ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].x_op[3]" valueReference="1410303" description="Operating state Ft1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].x_op[4]" valueReference="1410304" description="Operating state Ft2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].x_op[5]" valueReference="1410305" description="Operating state l̇m1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].x_op[6]" valueReference="1410306" description="Operating state l̇m2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].x_op[7]" valueReference="1410307" description="Operating state a1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].x_op[8]" valueReference="1410308" description="Operating state a2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[1,1]" valueReference="1411101" description="Gain of the biceps on θ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[1,2]" valueReference="1411102" description="Gain of the biceps on θ̇ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[1,3]" valueReference="1411103" description="Gain of the biceps on Ft1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[1,4]" valueReference="1411104" description="Gain of the biceps on Ft2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[1,5]" valueReference="1411105" description="Gain of the biceps on l̇m1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[1,6]" valueReference="1411106" description="Gain of the biceps on l̇m2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[1,7]" valueReference="1411107" description="Gain of the biceps on a1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[1,8]" valueReference="1411108" description="Gain of the biceps on a2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[2,1]" valueReference="1411201" description="Gain of the triceps on θ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[2,2]" valueReference="1411202" description="Gain of the triceps on θ̇ of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[2,3]" valueReference="1411203" description="Gain of the triceps on Ft1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[2,4]" valueReference="1411204" description="Gain of the triceps on Ft2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[2,5]" valueReference="1411205" description="Gain of the triceps on l̇m1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[2,6]" valueReference="1411206" description="Gain of the triceps on l̇m2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[2,7]" valueReference="1411207" description="Gain of the triceps on a1 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[41].K[2,8]" valueReference="1411208" description="Gain of the triceps on a2 of the schedule's point 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].angle" valueReference="1420000" description="Angle of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].u_op[1]" valueReference="1420101" description="Holding excitation of the biceps of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].u_op[2]" valueReference="1420102" description="Holding excitation of the triceps of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K_integral[1]" valueReference="1420201" description="LQI gain Kξ of the biceps of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K_integral[2]" valueReference="1420202" description="LQI gain Kξ of the triceps of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].x_op[1]" valueReference="1420301" description="Operating state θ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].x_op[2]" valueReference="1420302" description="Operating state θ̇ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].x_op[3]" valueReference="1420303" description="Operating state Ft1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].x_op[4]" valueReference="1420304" description="Operating state Ft2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].x_op[5]" valueReference="1420305" description="Operating state l̇m1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].x_op[6]" valueReference="1420306" description="Operating state l̇m2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].x_op[7]" valueReference="1420307" description="Operating state a1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].x_op[8]" valueReference="1420308" description="Operating state a2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[1,1]" valueReference="1421101" description="Gain of the biceps on θ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[1,2]" valueReference="1421102" description="Gain of the biceps on θ̇ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[1,3]" valueReference="1421103" description="Gain of the biceps on Ft1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[1,4]" valueReference="1421104" description="Gain of the biceps on Ft2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[1,5]" valueReference="1421105" description="Gain of the biceps on l̇m1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[1,6]" valueReference="1421106" description="Gain of the biceps on l̇m2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[1,7]" valueReference="1421107" description="Gain of the biceps on a1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[1,8]" valueReference="1421108" description="Gain of the biceps on a2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[2,1]" valueReference="1421201" description="Gain of the triceps on θ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[2,2]" valueReference="1421202" description="Gain of the triceps on θ̇ of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[2,3]" valueReference="1421203" description="Gain of the triceps on Ft1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[2,4]" valueReference="1421204" description="Gain of the triceps on Ft2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[2,5]" valueReference="1421205" description="Gain of the triceps on l̇m1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[2,6]" valueReference="1421206" description="Gain of the triceps on l̇m2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[2,7]" valueReference="1421207" description="Gain of the triceps on a1 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[42].K[2,8]" valueReference="1421208" description="Gain of the triceps on a2 of the schedule's point 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].angle" valueReference="1430000" description="Angle of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].u_op[1]" valueReference="1430101" description="Holding excitation of the biceps of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].u_op[2]" valueReference="1430102" description="Holding excitation of the triceps of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K_integral[1]" valueReference="1430201" description="LQI gain Kξ of the biceps of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K_integral[2]" valueReference="1430202" description="LQI gain Kξ of the triceps of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].x_op[1]" valueReference="1430301" description="Operating state θ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].x_op[2]" valueReference="1430302" description="Operating state θ̇ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].x_op[3]" valueReference="1430303" description="Operating state Ft1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].x_op[4]" valueReference="1430304" description="Operating state Ft2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].x_op[5]" valueReference="1430305" description="Operating state l̇m1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].x_op[6]" valueReference="1430306" description="Operating state l̇m2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].x_op[7]" valueReference="1430307" description="Operating state a1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].x_op[8]" valueReference="1430308" description="Operating state a2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[1,1]" valueReference="1431101" description="Gain of the biceps on θ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[1,2]" valueReference="1431102" description="Gain of the biceps on θ̇ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[1,3]" valueReference="1431103" description="Gain of the biceps on Ft1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[1,4]" valueReference="1431104" description="Gain of the biceps on Ft2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[1,5]" valueReference="1431105" description="Gain of the biceps on l̇m1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[1,6]" valueReference="1431106" description="Gain of the biceps on l̇m2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[1,7]" valueReference="1431107" description="Gain of the biceps on a1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[1,8]" valueReference="1431108" description="Gain of the biceps on a2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[2,1]" valueReference="1431201" description="Gain of the triceps on θ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[2,2]" valueReference="1431202" description="Gain of the triceps on θ̇ of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[2,3]" valueReference="1431203" description="Gain of the triceps on Ft1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[2,4]" valueReference="1431204" description="Gain of the triceps on Ft2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[2,5]" valueReference="1431205" description="Gain of the triceps on l̇m1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[2,6]" valueReference="1431206" description="Gain of the triceps on l̇m2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[2,7]" valueReference="1431207" description="Gain of the triceps on a1 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[43].K[2,8]" valueReference="1431208" description="Gain of the triceps on a2 of the schedule's point 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].angle" valueReference="1440000" description="Angle of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].u_op[1]" valueReference="1440101" description="Holding excitation of the biceps of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].u_op[2]" valueReference="1440102" description="Holding excitation of the triceps of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K_integral[1]" valueReference="1440201" description="LQI gain Kξ of the biceps of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K_integral[2]" valueReference="1440202" description="LQI gain Kξ of the triceps of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].x_op[1]" valueReference="1440301" description="Operating state θ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].x_op[2]" valueReference="1440302" description="Operating state θ̇ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].x_op[3]" valueReference="1440303" description="Operating state Ft1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].x_op[4]" valueReference="1440304" description="Operating state Ft2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].x_op[5]" valueReference="1440305" description="Operating state l̇m1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].x_op[6]" valueReference="1440306" description="Operating state l̇m2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].x_op[7]" valueReference="1440307" description="Operating state a1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].x_op[8]" valueReference="1440308" description="Operating state a2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[1,1]" valueReference="1441101" description="Gain of the biceps on θ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[1,2]" valueReference="1441102" description="Gain of the biceps on θ̇ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[1,3]" valueReference="1441103" description="Gain of the biceps on Ft1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[1,4]" valueReference="1441104" description="Gain of the biceps on Ft2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[1,5]" valueReference="1441105" description="Gain of the biceps on l̇m1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[1,6]" valueReference="1441106" description="Gain of the biceps on l̇m2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[1,7]" valueReference="1441107" description="Gain of the biceps on a1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[1,8]" valueReference="1441108" description="Gain of the biceps on a2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[2,1]" valueReference="1441201" description="Gain of the triceps on θ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[2,2]" valueReference="1441202" description="Gain of the triceps on θ̇ of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[2,3]" valueReference="1441203" description="Gain of the triceps on Ft1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[2,4]" valueReference="1441204" description="Gain of the triceps on Ft2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[2,5]" valueReference="1441205" description="Gain of the triceps on l̇m1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[2,6]" valueReference="1441206" description="Gain of the triceps on l̇m2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[2,7]" valueReference="1441207" description="Gain of the triceps on a1 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[44].K[2,8]" valueReference="1441208" description="Gain of the triceps on a2 of the schedule's point 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].angle" valueReference="1450000" description="Angle of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].u_op[1]" valueReference="1450101" description="Holding excitation of the biceps of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].u_op[2]" valueReference="1450102" description="Holding excitation of the triceps of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K_integral[1]" valueReference="1450201" description="LQI gain Kξ of the biceps of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K_integral[2]" valueReference="1450202" description="LQI gain Kξ of the triceps of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].x_op[1]" valueReference="1450301" description="Operating state θ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].x_op[2]" valueReference="1450302" description="Operating state θ̇ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].x_op[3]" valueReference="1450303" description="Operating state Ft1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].x_op[4]" valueReference="1450304" description="Operating state Ft2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].x_op[5]" valueReference="1450305" description="Operating state l̇m1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].x_op[6]" valueReference="1450306" description="Operating state l̇m2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].x_op[7]" valueReference="1450307" description="Operating state a1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].x_op[8]" valueReference="1450308" description="Operating state a2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[1,1]" valueReference="1451101" description="Gain of the biceps on θ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[1,2]" valueReference="1451102" description="Gain of the biceps on θ̇ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[1,3]" valueReference="1451103" description="Gain of the biceps on Ft1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[1,4]" valueReference="1451104" description="Gain of the biceps on Ft2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[1,5]" valueReference="1451105" description="Gain of the biceps on l̇m1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[1,6]" valueReference="1451106" description="Gain of the biceps on l̇m2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[1,7]" valueReference="1451107" description="Gain of the biceps on a1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[1,8]" valueReference="1451108" description="Gain of the biceps on a2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[2,1]" valueReference="1451201" description="Gain of the triceps on θ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[2,2]" valueReference="1451202" description="Gain of the triceps on θ̇ of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[2,3]" valueReference="1451203" description="Gain of the triceps on Ft1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[2,4]" valueReference="1451204" description="Gain of the triceps on Ft2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[2,5]" valueReference="1451205" description="Gain of the triceps on l̇m1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[2,6]" valueReference="1451206" description="Gain of the triceps on l̇m2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[2,7]" valueReference="1451207" description="Gain of the triceps on a1 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[45].K[2,8]" valueReference="1451208" description="Gain of the triceps on a2 of the schedule's point 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].angle" valueReference="1460000" description="Angle of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].u_op[1]" valueReference="1460101" description="Holding excitation of the biceps of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].u_op[2]" valueReference="1460102" description="Holding excitation of the triceps of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K_integral[1]" valueReference="1460201" description="LQI gain Kξ of the biceps of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K_integral[2]" valueReference="1460202" description="LQI gain Kξ of the triceps of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].x_op[1]" valueReference="1460301" description="Operating state θ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].x_op[2]" valueReference="1460302" description="Operating state θ̇ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].x_op[3]" valueReference="1460303" description="Operating state Ft1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].x_op[4]" valueReference="1460304" description="Operating state Ft2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].x_op[5]" valueReference="1460305" description="Operating state l̇m1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].x_op[6]" valueReference="1460306" description="Operating state l̇m2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].x_op[7]" valueReference="1460307" description="Operating state a1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].x_op[8]" valueReference="1460308" description="Operating state a2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[1,1]" valueReference="1461101" description="Gain of the biceps on θ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[1,2]" valueReference="1461102" description="Gain of the biceps on θ̇ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[1,3]" valueReference="1461103" description="Gain of the biceps on Ft1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[1,4]" valueReference="1461104" description="Gain of the biceps on Ft2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[1,5]" valueReference="1461105" description="Gain of the biceps on l̇m1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[1,6]" valueReference="1461106" description="Gain of the biceps on l̇m2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[1,7]" valueReference="1461107" description="Gain of the biceps on a1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[1,8]" valueReference="1461108" description="Gain of the biceps on a2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[2,1]" valueReference="1461201" description="Gain of the triceps on θ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[2,2]" valueReference="1461202" description="Gain of the triceps on θ̇ of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[2,3]" valueReference="1461203" description="Gain of the triceps on Ft1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[2,4]" valueReference="1461204" description="Gain of the triceps on Ft2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[2,5]" valueReference="1461205" description="Gain of the triceps on l̇m1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[2,6]" valueReference="1461206" description="Gain of the triceps on l̇m2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[2,7]" valueReference="1461207" description="Gain of the triceps on a1 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[46].K[2,8]" valueReference="1461208" description="Gain of the triceps on a2 of the schedule's point 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].angle" valueReference="1470000" description="Angle of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].u_op[1]" valueReference="1470101" description="Holding excitation of the biceps of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].u_op[2]" valueReference="1470102" description="Holding excitation of the triceps of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K_integral[1]" valueReference="1470201" description="LQI gain Kξ of the biceps of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K_integral[2]" valueReference="1470202" description="LQI gain Kξ of the triceps of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].x_op[1]" valueReference="1470301" description="Operating state θ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].x_op[2]" valueReference="1470302" description="Operating state θ̇ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].x_op[3]" valueReference="1470303" description="Operating state Ft1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].x_op[4]" valueReference="1470304" description="Operating state Ft2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].x_op[5]" valueReference="1470305" description="Operating state l̇m1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].x_op[6]" valueReference="1470306" description="Operating state l̇m2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].x_op[7]" valueReference="1470307" description="Operating state a1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].x_op[8]" valueReference="1470308" description="Operating state a2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[1,1]" valueReference="1471101" description="Gain of the biceps on θ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[1,2]" valueReference="1471102" description="Gain of the biceps on θ̇ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[1,3]" valueReference="1471103" description="Gain of the biceps on Ft1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[1,4]" valueReference="1471104" description="Gain of the biceps on Ft2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[1,5]" valueReference="1471105" description="Gain of the biceps on l̇m1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[1,6]" valueReference="1471106" description="Gain of the biceps on l̇m2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[1,7]" valueReference="1471107" description="Gain of the biceps on a1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[1,8]" valueReference="1471108" description="Gain of the biceps on a2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[2,1]" valueReference="1471201" description="Gain of the triceps on θ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[2,2]" valueReference="1471202" description="Gain of the triceps on θ̇ of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[2,3]" valueReference="1471203" description="Gain of the triceps on Ft1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[2,4]" valueReference="1471204" description="Gain of the triceps on Ft2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[2,5]" valueReference="1471205" description="Gain of the triceps on l̇m1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[2,6]" valueReference="1471206" description="Gain of the triceps on l̇m2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[2,7]" valueReference="1471207" description="Gain of the triceps on a1 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[47].K[2,8]" valueReference="1471208" description="Gain of the triceps on a2 of the schedule's point 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].angle" valueReference="1480000" description="Angle of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].u_op[1]" valueReference="1480101" description="Holding excitation of the biceps of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].u_op[2]" valueReference="1480102" description="Holding excitation of the triceps of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K_integral[1]" valueReference="1480201" description="LQI gain Kξ of the biceps of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K_integral[2]" valueReference="1480202" description="LQI gain Kξ of the triceps of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngleIntegral"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].x_op[1]" valueReference="1480301" description="Operating state θ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].x_op[2]" valueReference="1480302" description="Operating state θ̇ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].x_op[3]" valueReference="1480303" description="Operating state Ft1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].x_op[4]" valueReference="1480304" description="Operating state Ft2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].x_op[5]" valueReference="1480305" description="Operating state l̇m1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].x_op[6]" valueReference="1480306" description="Operating state l̇m2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].x_op[7]" valueReference="1480307" description="Operating state a1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].x_op[8]" valueReference="1480308" description="Operating state a2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[1,1]" valueReference="1481101" description="Gain of the biceps on θ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[1,2]" valueReference="1481102" description="Gain of the biceps on θ̇ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[1,3]" valueReference="1481103" description="Gain of the biceps on Ft1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[1,4]" valueReference="1481104" description="Gain of the biceps on Ft2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[1,5]" valueReference="1481105" description="Gain of the biceps on l̇m1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[1,6]" valueReference="1481106" description="Gain of the biceps on l̇m2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[1,7]" valueReference="1481107" description="Gain of the biceps on a1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[1,8]" valueReference="1481108" description="Gain of the biceps on a2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[2,1]" valueReference="1481201" description="Gain of the triceps on θ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngle"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[2,2]" valueReference="1481202" description="Gain of the triceps on θ̇ of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerAngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[2,3]" valueReference="1481203" description="Gain of the triceps on Ft1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[2,4]" valueReference="1481204" description="Gain of the triceps on Ft2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerForce"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[2,5]" valueReference="1481205" description="Gain of the triceps on l̇m1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[2,6]" valueReference="1481206" description="Gain of the triceps on l̇m2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="GainPerVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[2,7]" valueReference="1481207" description="Gain of the triceps on a1 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
    <ScalarVariable name="schedule[48].K[2,8]" valueReference="1481208" description="Gain of the triceps on a2 of the schedule's point 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Dimensionless"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="4 5 6 7 8 9 10 11 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="3" dependencies="4 5 6 7 8 9 10 11 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="3" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="61" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 46 47 48 49 50 51 52 53 54 55 57 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
      <Unknown index="1135"/>
      <Unknown index="1136"/>
      <Unknown index="1137"/>
      <Unknown index="1138"/>
      <Unknown index="1139"/>
      <Unknown index="1140"/>
      <Unknown index="1141"/>
      <Unknown index="1142"/>
      <Unknown index="1143"/>
      <Unknown index="1144"/>
      <Unknown index="1145"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1257"/>
      <Unknown index="1258"/>
      <Unknown index="1259"/>
      <Unknown index="1260"/>
      <Unknown index="1261"/>
      <Unknown index="1262"/>
      <Unknown index="1263"/>
      <Unknown index="1264"/>
      <Unknown index="1265"/>
      <Unknown index="1266"/>
      <Unknown index="1267"/>
      <Unknown index="1268"/>
      <Unknown index="1269"/>
      <Unknown index="1270"/>
      <Unknown index="1271"/>
      <Unknown index="1272"/>
      <Unknown index="1273"/>
      <Unknown index="1274"/>
      <Unknown index="1275"/>
      <Unknown index="1276"/>
      <Unknown index="1277"/>
      <Unknown index="1278"/>
      <Unknown index="1279"/>
      <Unknown index="1280"/>
      <Unknown index="1281"/>
      <Unknown index="1282"/>
      <Unknown index="1283"/>
      <Unknown index="1284"/>
      <Unknown index="1285"/>
      <Unknown index="1286"/>
      <Unknown index="1287"/>
      <Unknown index="1288"/>
      <Unknown index="1289"/>
      <Unknown index="1290"/>
      <Unknown index="1291"/>
      <Unknown index="1292"/>
      <Unknown index="1293"/>
      <Unknown index="1294"/>
      <Unknown index="1295"/>
      <Unknown index="1296"/>
      <Unknown index="1297"/>
      <Unknown index="1298"/>
      <Unknown index="1299"/>
      <Unknown index="1300"/>
      <Unknown index="1301"/>
      <Unknown index="1302"/>
      <Unknown index="1303"/>
      <Unknown index="1304"/>
      <Unknown index="1305"/>
      <Unknown index="1306"/>
      <Unknown index="1307"/>
      <Unknown index="1308"/>
      <Unknown index="1309"/>
      <Unknown index="1310"/>
      <Unknown index="1311"/>
      <Unknown index="1312"/>
      <Unknown index="1313"/>
      <Unknown index="1314"/>
      <Unknown index="1315"/>
      <Unknown index="1316"/>
      <Unknown index="1317"/>
      <Unknown index="1318"/>
      <Unknown index="1319"/>
      <Unknown index="1320"/>
      <Unknown index="1321"/>
      <Unknown index="1322"/>
      <Unknown index="1323"/>
      <Unknown index="1324"/>
      <Unknown index="1325"/>
      <Unknown index="1326"/>
      <Unknown index="1327"/>
      <Unknown index="1328"/>
      <Unknown index="1329"/>
      <Unknown index="1330"/>
      <Unknown index="1331"/>
      <Unknown index="1332"/>
      <Unknown index="1333"/>
      <Unknown index="1334"/>
      <Unknown index="1335"/>
      <Unknown index="1336"/>
      <Unknown index="1337"/>
      <Unknown index="1338"/>
      <Unknown index="1339"/>
      <Unknown index="1340"/>
      <Unknown index="1341"/>
      <Unknown index="1342"/>
      <Unknown index="1343"/>
      <Unknown index="1344"/>
      <Unknown index="1345"/>
      <Unknown index="1346"/>
      <Unknown index="1347"/>
      <Unknown index="1348"/>
      <Unknown index="1349"/>
      <Unknown index="1350"/>
      <Unknown index="1351"/>
      <Unknown index="1352"/>
      <Unknown index="1353"/>
      <Unknown index="1354"/>
      <Unknown index="1355"/>
      <Unknown index="1356"/>
      <Unknown index="1357"/>
      <Unknown index="1358"/>
      <Unknown index="1359"/>
      <Unknown index="1360"/>
      <Unknown index="1361"/>
      <Unknown index="1362"/>
      <Unknown index="1363"/>
      <Unknown index="1364"/>
      <Unknown index="1365"/>
      <Unknown index="1366"/>
      <Unknown index="1367"/>
      <Unknown index="1368"/>
      <Unknown index="1369"/>
      <Unknown index="1370"/>
      <Unknown index="1371"/>
      <Unknown index="1372"/>
      <Unknown index="1373"/>
      <Unknown index="1374"/>
      <Unknown index="1375"/>
      <Unknown index="1376"/>
      <Unknown index="1377"/>
      <Unknown index="1378"/>
      <Unknown index="1379"/>
      <Unknown index="1380"/>
      <Unknown index="1381"/>
      <Unknown index="1382"/>
      <Unknown index="1383"/>
      <Unknown index="1384"/>
      <Unknown index="1385"/>
      <Unknown index="1386"/>
      <Unknown index="1387"/>
      <Unknown index="1388"/>
      <Unknown index="1389"/>
      <Unknown index="1390"/>
      <Unknown index="1391"/>
      <Unknown index="1392"/>
      <Unknown index="1393"/>
      <Unknown index="1394"/>
      <Unknown index="1395"/>
      <Unknown index="1396"/>
      <Unknown index="1397"/>
      <Unknown index="1398"/>
      <Unknown index="1399"/>
      <Unknown index="1400"/>
      <Unknown index="1401"/>
      <Unknown index="1402"/>
      <Unknown index="1403"/>
      <Unknown index="1404"/>
      <Unknown index="1405"/>
      <Unknown index="1406"/>
      <Unknown index="1407"/>
      <Unknown index="1408"/>
      <Unknown index="1409"/>
      <Unknown index="1410"/>
      <Unknown index="1411"/>
      <Unknown index="1412"/>
      <Unknown index="1413"/>
      <Unknown index="1414"/>
      <Unknown index="1415"/>
      <Unknown index="1416"/>
      <Unknown index="1417"/>
      <Unknown index="1418"/>
      <Unknown index="1419"/>
      <Unknown index="1420"/>
      <Unknown index="1421"/>
      <Unknown index="1422"/>
      <Unknown index="1423"/>
      <Unknown index="1424"/>
      <Unknown index="1425"/>
      <Unknown index="1426"/>
      <Unknown index="1427"/>
      <Unknown index="1428"/>
      <Unknown index="1429"/>
      <Unknown index="1430"/>
      <Unknown index="1431"/>
      <Unknown index="1432"/>
      <Unknown index="1433"/>
      <Unknown index="1434"/>
      <Unknown index="1435"/>
      <Unknown index="1436"/>
      <Unknown index="1437"/>
      <Unknown index="1438"/>
      <Unknown index="1439"/>
      <Unknown index="1440"/>
      <Unknown index="1441"/>
      <Unknown index="1442"/>
      <Unknown index="1443"/>
      <Unknown index="1444"/>
      <Unknown index="1445"/>
      <Unknown index="1446"/>
      <Unknown index="1447"/>
      <Unknown index="1448"/>
      <Unknown index="1449"/>
      <Unknown index="1450"/>
      <Unknown index="1451"/>
      <Unknown index="1452"/>
      <Unknown index="1453"/>
      <Unknown index="1454"/>
      <Unknown index="1455"/>
      <Unknown index="1456"/>
      <Unknown index="1457"/>
      <Unknown index="1458"/>
      <Unknown index="1459"/>
      <Unknown index="1460"/>
      <Unknown index="1461"/>
      <Unknown index="1462"/>
      <Unknown index="1463"/>
      <Unknown index="1464"/>
      <Unknown index="1465"/>
      <Unknown index="1466"/>
      <Unknown index="1467"/>
      <Unknown index="1468"/>
      <Unknown index="1469"/>
      <Unknown index="1470"/>
      <Unknown index="1471"/>
      <Unknown index="1472"/>
      <Unknown index="1473"/>
      <Unknown index="1474"/>
      <Unknown index="1475"/>
      <Unknown index="1476"/>
      <Unknown index="1477"/>
      <Unknown index="1478"/>
      <Unknown index="1479"/>
      <Unknown index="1480"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
