<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Forearm reference" guid="{8e1b7d3c-46a2-4f90-b5e8-2c7a9d0f61b4}" description="Minimum-jerk reference movement (angle, angular velocity and acceleration) from start_angle to target_angle, for the reference inputs of forearm_lqr" version="0.1.0" generationTool="forearm (cargo xtask)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="forearm_reference" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s"/>
    </SimpleType>
    <SimpleType name="AngularAcceleration">
      <Real quantity="AngularAcceleration" unit="rad/s2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real declaredType="Time"/>
    </ScalarVariable>
    <ScalarVariable name="reference.angle" valueReference="1" description="Reference angle θr(t) = start_angle + (target_angle − start_angle)(10s³ − 15s⁴ + 6s⁵), s = (t − start_time)/duration clamped to [0, 1] (minimum jerk, Flash &amp; Hogan 1985)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" min="-3.141592653589793" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="reference.velocity" valueReference="2" description="Reference angular velocity dθr/dt = (target_angle − start_angle)/duration · (30s² − 60s³ + 30s⁴); 0 before and after the movement" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="reference.acceleration" valueReference="3" description="Reference angular acceleration d²θr/dt² = (target_angle − start_angle)/duration² · (60s − 180s² + 120s³); 0 before and after the movement" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <ScalarVariable name="start_angle" valueReference="100" description="Angle the movement starts from at rest (θ = 0: the forearm horizontal)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="target_angle" valueReference="101" description="Angle the movement ends at, at rest (default −π/4: elbow flexion from 90° to 135°)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="start_time" valueReference="102" description="Time the movement starts; before it the reference rests at start_angle" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="duration" valueReference="103" description="Duration of the movement, at least 1 ms; after start_time + duration the reference rests at target_angle" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" min="0.0" start="0.5"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="4" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="3" dependencies="1 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="4" dependencies="1 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
