<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Forearm reference" description="Minimum-jerk reference movement (angle, angular velocity and acceleration) from start_angle to target_angle, for the reference inputs of forearm_lqr" version="0.1.0" instantiationToken="{8e1b7d3c-46a2-4f90-b5e8-2c7a9d0f61b4}" generationTool="forearm (cargo xtask)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="forearm_reference" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Time" unit="s"/>
    <Float64Type name="Angle" unit="rad"/>
    <Float64Type name="AngularVelocity" unit="rad/s"/>
    <Float64Type name="AngularAcceleration" unit="rad/s2"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes: tendons turning slack or taut, initialisation, resets"/>
    <Category name="logStatusWarning" description="Calls that returned fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi3Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi3Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi3Fatal"/>
    <Category name="logAll" description="Every call and every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="reference.angle" valueReference="1" description="Reference angle θr(t) = start_angle + (target_angle − start_angle)(10s³ − 15s⁴ + 6s⁵), s = (t − start_time)/duration clamped to [0, 1] (minimum jerk, Flash &amp; Hogan 1985)" causality="output" variability="continuous" initial="calculated" declaredType="Angle" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="reference.velocity" valueReference="2" description="Reference angular velocity dθr/dt = (target_angle − start_angle)/duration · (30s² − 60s³ + 30s⁴); 0 before and after the movement" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="reference.acceleration" valueReference="3" description="Reference angular acceleration d²θr/dt² = (target_angle − start_angle)/duration² · (60s − 180s² + 120s³); 0 before and after the movement" causality="output" variability="continuous" initial="calculated" declaredType="AngularAcceleration"/>
    <Float64 name="start_angle" valueReference="100" description="Angle the movement starts from at rest (θ = 0: the forearm horizontal)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    <Float64 name="target_angle" valueReference="101" description="Angle the movement ends at, at rest (default −π/4: elbow flexion from 90° to 135°)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="-0.7853981633974483"/>
    <Float64 name="start_time" valueReference="102" description="Time the movement starts; before it the reference rests at start_angle" causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0"/>
    <Float64 name="duration" valueReference="103" description="Duration of the movement, at least 1 ms; after start_time + duration the reference rests at target_angle" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="0.5"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="0" dependenciesKind="dependent"/>
    <Output valueReference="2" dependencies="0" dependenciesKind="dependent"/>
    <Output valueReference="3" dependencies="0" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="1" dependencies="0 100 101 102 103" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="2" dependencies="0 100 101 102 103" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="3" dependencies="0 100 101 102 103" dependenciesKind="dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
