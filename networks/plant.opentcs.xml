<?xml version='1.0' encoding='UTF-8' standalone='yes'?>
<model version="7.0.0" name="plant">
  <point name="B0" positionX="0" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B0 --- B1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B1" positionX="6000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B1 --- B2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B2" positionX="12000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B2 --- B3"/>
    <outgoingPath name="B2 --- CH1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B3" positionX="18000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B3 --- B4"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B4" positionX="24000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B4 --- B5"/>
    <outgoingPath name="B4 --- A1"/>
    <outgoingPath name="B4 --- RA1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B5" positionX="30000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B5 --- B6"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B6" positionX="36000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B6 --- B7"/>
    <outgoingPath name="B6 --- CH2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B7" positionX="42000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B7 --- B8"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B8" positionX="48000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B8 --- B9"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B9" positionX="54000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B9 --- B10"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B10" positionX="60000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B10 --- B11"/>
    <outgoingPath name="B10 --- CH3"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B11" positionX="66000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B11 --- B12"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="B12" positionX="72000" positionY="0" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="B12 --- E1"/>
    <outgoingPath name="B12 --- GO1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="E1" positionX="72000" positionY="8000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="E1 --- E2"/>
    <outgoingPath name="E1 --- GO2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="E2" positionX="72000" positionY="16000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="E2 --- E3"/>
    <outgoingPath name="E2 --- GO3"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="E3" positionX="72000" positionY="24000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="E3 --- E4"/>
    <outgoingPath name="E3 --- GO4"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="E4" positionX="72000" positionY="32000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="E4 --- T0"/>
    <outgoingPath name="E4 --- GO5"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T0" positionX="72000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T0 --- T1"/>
    <outgoingPath name="T0 --- PK1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T1" positionX="66000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T1 --- T2"/>
    <outgoingPath name="T1 --- PK2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T2" positionX="60000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T2 --- T3"/>
    <outgoingPath name="T2 --- PK3"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T3" positionX="54000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T3 --- T4"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T4" positionX="48000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T4 --- T5"/>
    <outgoingPath name="T4 --- C4"/>
    <outgoingPath name="T4 --- RC1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T5" positionX="42000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T5 --- T6"/>
    <outgoingPath name="T5 --- PK4"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T6" positionX="36000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T6 --- T7"/>
    <outgoingPath name="T6 --- PK5"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T7" positionX="30000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T7 --- T8"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T8" positionX="24000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T8 --- T9"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T9" positionX="18000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T9 --- T10"/>
    <outgoingPath name="T9 --- PK6"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T10" positionX="12000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T10 --- T11"/>
    <outgoingPath name="T10 --- PK7"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T11" positionX="6000" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T11 --- T12"/>
    <outgoingPath name="T11 --- PK8"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="T12" positionX="0" positionY="40000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="T12 --- W1"/>
    <outgoingPath name="T12 --- GI1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="W1" positionX="0" positionY="32000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="W1 --- W2"/>
    <outgoingPath name="W1 --- GI2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="W2" positionX="0" positionY="24000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="W2 --- W3"/>
    <outgoingPath name="W2 --- GI3"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="W3" positionX="0" positionY="16000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="W3 --- W4"/>
    <outgoingPath name="W3 --- GI4"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="W4" positionX="0" positionY="8000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="W4 --- B0"/>
    <outgoingPath name="W4 --- GI5"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="A1" positionX="24000" positionY="8000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="A1 --- A2"/>
    <outgoingPath name="A1 --- RA2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="A2" positionX="24000" positionY="16000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="A2 --- A3"/>
    <outgoingPath name="A2 --- RA3"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="A3" positionX="24000" positionY="24000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="A3 --- A4"/>
    <outgoingPath name="A3 --- RA4"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="A4" positionX="24000" positionY="32000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="A4 --- T8"/>
    <outgoingPath name="A4 --- RA5"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="C4" positionX="48000" positionY="32000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="C4 --- C3"/>
    <outgoingPath name="C4 --- RC2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="C3" positionX="48000" positionY="24000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="C3 --- C2"/>
    <outgoingPath name="C3 --- RC3"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="C2" positionX="48000" positionY="16000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="C2 --- C1"/>
    <outgoingPath name="C2 --- RC4"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="C1" positionX="48000" positionY="8000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="C1 --- B8"/>
    <outgoingPath name="C1 --- RC5"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="RA1" positionX="27000" positionY="4000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="RA1 --- A1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="RA2" positionX="21000" positionY="12000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="RA2 --- A2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="RA3" positionX="27000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="RA3 --- A3"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="RA4" positionX="21000" positionY="28000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="RA4 --- A4"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="RA5" positionX="27000" positionY="36000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="RA5 --- T8"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="RC1" positionX="51000" positionY="36000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="RC1 --- C4"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="RC2" positionX="45000" positionY="28000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="RC2 --- C3"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="RC3" positionX="51000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="RC3 --- C2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="RC4" positionX="45000" positionY="12000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="RC4 --- C1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="RC5" positionX="51000" positionY="4000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="RC5 --- B8"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="GI1" positionX="-4000" positionY="36000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="GI1 --- W1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="GO1" positionX="76000" positionY="4000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="GO1 --- E1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="GI2" positionX="-4000" positionY="28000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="GI2 --- W2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="GO2" positionX="76000" positionY="12000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="GO2 --- E2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="GI3" positionX="-4000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="GI3 --- W3"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="GO3" positionX="76000" positionY="20000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="GO3 --- E3"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="GI4" positionX="-4000" positionY="12000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="GI4 --- W4"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="GO4" positionX="76000" positionY="28000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="GO4 --- E4"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="GI5" positionX="-4000" positionY="4000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="GI5 --- B0"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="GO5" positionX="76000" positionY="36000" positionZ="0" vehicleOrientationAngle="NaN" type="HALT_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="GO5 --- T0"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="PK1" positionX="69000" positionY="44000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="PK1 --- T1"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="PK2" positionX="63000" positionY="44000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="PK2 --- T2"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="PK3" positionX="57000" positionY="44000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="PK3 --- T3"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="PK4" positionX="39000" positionY="44000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="PK4 --- T6"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="PK5" positionX="33000" positionY="44000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="PK5 --- T7"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="PK6" positionX="15000" positionY="44000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="PK6 --- T10"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="PK7" positionX="9000" positionY="44000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="PK7 --- T11"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="PK8" positionX="3000" positionY="44000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="PK8 --- T12"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="CH1" positionX="12000" positionY="-6000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="CH2" positionX="36000" positionY="-6000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <point name="CH3" positionX="60000" positionY="-6000" positionZ="0" vehicleOrientationAngle="NaN" type="PARK_POSITION">
    <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" referenceOffsetY="0"/>
    <outgoingPath name="CH3 --- B10"/>
    <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>
  </point>
  <path name="B0 --- B1" sourcePoint="B0" destinationPoint="B1" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B1 --- B2" sourcePoint="B1" destinationPoint="B2" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B2 --- B3" sourcePoint="B2" destinationPoint="B3" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B3 --- B4" sourcePoint="B3" destinationPoint="B4" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B4 --- B5" sourcePoint="B4" destinationPoint="B5" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B5 --- B6" sourcePoint="B5" destinationPoint="B6" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B6 --- B7" sourcePoint="B6" destinationPoint="B7" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B7 --- B8" sourcePoint="B7" destinationPoint="B8" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B8 --- B9" sourcePoint="B8" destinationPoint="B9" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B9 --- B10" sourcePoint="B9" destinationPoint="B10" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B10 --- B11" sourcePoint="B10" destinationPoint="B11" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B11 --- B12" sourcePoint="B11" destinationPoint="B12" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B12 --- E1" sourcePoint="B12" destinationPoint="E1" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="E1 --- E2" sourcePoint="E1" destinationPoint="E2" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="E2 --- E3" sourcePoint="E2" destinationPoint="E3" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="E3 --- E4" sourcePoint="E3" destinationPoint="E4" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="E4 --- T0" sourcePoint="E4" destinationPoint="T0" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T0 --- T1" sourcePoint="T0" destinationPoint="T1" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T1 --- T2" sourcePoint="T1" destinationPoint="T2" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T2 --- T3" sourcePoint="T2" destinationPoint="T3" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T3 --- T4" sourcePoint="T3" destinationPoint="T4" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T4 --- T5" sourcePoint="T4" destinationPoint="T5" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T5 --- T6" sourcePoint="T5" destinationPoint="T6" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T6 --- T7" sourcePoint="T6" destinationPoint="T7" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T7 --- T8" sourcePoint="T7" destinationPoint="T8" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T8 --- T9" sourcePoint="T8" destinationPoint="T9" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T9 --- T10" sourcePoint="T9" destinationPoint="T10" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T10 --- T11" sourcePoint="T10" destinationPoint="T11" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T11 --- T12" sourcePoint="T11" destinationPoint="T12" length="6000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T12 --- W1" sourcePoint="T12" destinationPoint="W1" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="W1 --- W2" sourcePoint="W1" destinationPoint="W2" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="W2 --- W3" sourcePoint="W2" destinationPoint="W3" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="W3 --- W4" sourcePoint="W3" destinationPoint="W4" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="W4 --- B0" sourcePoint="W4" destinationPoint="B0" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B4 --- A1" sourcePoint="B4" destinationPoint="A1" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="A1 --- A2" sourcePoint="A1" destinationPoint="A2" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="A2 --- A3" sourcePoint="A2" destinationPoint="A3" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="A3 --- A4" sourcePoint="A3" destinationPoint="A4" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="A4 --- T8" sourcePoint="A4" destinationPoint="T8" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="T4 --- C4" sourcePoint="T4" destinationPoint="C4" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="C4 --- C3" sourcePoint="C4" destinationPoint="C3" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="C3 --- C2" sourcePoint="C3" destinationPoint="C2" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="C2 --- C1" sourcePoint="C2" destinationPoint="C1" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="C1 --- B8" sourcePoint="C1" destinationPoint="B8" length="8000" maxVelocity="1000" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B4 --- RA1" sourcePoint="B4" destinationPoint="RA1" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="480" y="-40"/>
      <controlPoint x="540" y="-40"/>
    </pathLayout>
  </path>
  <path name="RA1 --- A1" sourcePoint="RA1" destinationPoint="A1" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="540" y="-120"/>
      <controlPoint x="480" y="-120"/>
    </pathLayout>
  </path>
  <path name="A1 --- RA2" sourcePoint="A1" destinationPoint="RA2" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="480" y="-200"/>
      <controlPoint x="420" y="-200"/>
    </pathLayout>
  </path>
  <path name="RA2 --- A2" sourcePoint="RA2" destinationPoint="A2" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="420" y="-280"/>
      <controlPoint x="480" y="-280"/>
    </pathLayout>
  </path>
  <path name="A2 --- RA3" sourcePoint="A2" destinationPoint="RA3" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="480" y="-360"/>
      <controlPoint x="540" y="-360"/>
    </pathLayout>
  </path>
  <path name="RA3 --- A3" sourcePoint="RA3" destinationPoint="A3" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="540" y="-440"/>
      <controlPoint x="480" y="-440"/>
    </pathLayout>
  </path>
  <path name="A3 --- RA4" sourcePoint="A3" destinationPoint="RA4" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="480" y="-520"/>
      <controlPoint x="420" y="-520"/>
    </pathLayout>
  </path>
  <path name="RA4 --- A4" sourcePoint="RA4" destinationPoint="A4" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="420" y="-600"/>
      <controlPoint x="480" y="-600"/>
    </pathLayout>
  </path>
  <path name="A4 --- RA5" sourcePoint="A4" destinationPoint="RA5" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="480" y="-680"/>
      <controlPoint x="540" y="-680"/>
    </pathLayout>
  </path>
  <path name="RA5 --- T8" sourcePoint="RA5" destinationPoint="T8" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="540" y="-760"/>
      <controlPoint x="480" y="-760"/>
    </pathLayout>
  </path>
  <path name="T4 --- RC1" sourcePoint="T4" destinationPoint="RC1" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="960" y="-760"/>
      <controlPoint x="1020" y="-760"/>
    </pathLayout>
  </path>
  <path name="RC1 --- C4" sourcePoint="RC1" destinationPoint="C4" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1020" y="-680"/>
      <controlPoint x="960" y="-680"/>
    </pathLayout>
  </path>
  <path name="C4 --- RC2" sourcePoint="C4" destinationPoint="RC2" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="960" y="-600"/>
      <controlPoint x="900" y="-600"/>
    </pathLayout>
  </path>
  <path name="RC2 --- C3" sourcePoint="RC2" destinationPoint="C3" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="900" y="-520"/>
      <controlPoint x="960" y="-520"/>
    </pathLayout>
  </path>
  <path name="C3 --- RC3" sourcePoint="C3" destinationPoint="RC3" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="960" y="-440"/>
      <controlPoint x="1020" y="-440"/>
    </pathLayout>
  </path>
  <path name="RC3 --- C2" sourcePoint="RC3" destinationPoint="C2" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1020" y="-360"/>
      <controlPoint x="960" y="-360"/>
    </pathLayout>
  </path>
  <path name="C2 --- RC4" sourcePoint="C2" destinationPoint="RC4" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="960" y="-280"/>
      <controlPoint x="900" y="-280"/>
    </pathLayout>
  </path>
  <path name="RC4 --- C1" sourcePoint="RC4" destinationPoint="C1" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="900" y="-200"/>
      <controlPoint x="960" y="-200"/>
    </pathLayout>
  </path>
  <path name="C1 --- RC5" sourcePoint="C1" destinationPoint="RC5" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="960" y="-120"/>
      <controlPoint x="1020" y="-120"/>
    </pathLayout>
  </path>
  <path name="RC5 --- B8" sourcePoint="RC5" destinationPoint="B8" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1020" y="-40"/>
      <controlPoint x="960" y="-40"/>
    </pathLayout>
  </path>
  <path name="T12 --- GI1" sourcePoint="T12" destinationPoint="GI1" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="-40" y="-800"/>
      <controlPoint x="-40" y="-720"/>
    </pathLayout>
  </path>
  <path name="GI1 --- W1" sourcePoint="GI1" destinationPoint="W1" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="-40" y="-720"/>
      <controlPoint x="-40" y="-640"/>
    </pathLayout>
  </path>
  <path name="B12 --- GO1" sourcePoint="B12" destinationPoint="GO1" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1480" y="0"/>
      <controlPoint x="1480" y="-80"/>
    </pathLayout>
  </path>
  <path name="GO1 --- E1" sourcePoint="GO1" destinationPoint="E1" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1480" y="-80"/>
      <controlPoint x="1480" y="-160"/>
    </pathLayout>
  </path>
  <path name="W1 --- GI2" sourcePoint="W1" destinationPoint="GI2" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="-40" y="-640"/>
      <controlPoint x="-40" y="-560"/>
    </pathLayout>
  </path>
  <path name="GI2 --- W2" sourcePoint="GI2" destinationPoint="W2" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="-40" y="-560"/>
      <controlPoint x="-40" y="-480"/>
    </pathLayout>
  </path>
  <path name="E1 --- GO2" sourcePoint="E1" destinationPoint="GO2" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1480" y="-160"/>
      <controlPoint x="1480" y="-240"/>
    </pathLayout>
  </path>
  <path name="GO2 --- E2" sourcePoint="GO2" destinationPoint="E2" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1480" y="-240"/>
      <controlPoint x="1480" y="-320"/>
    </pathLayout>
  </path>
  <path name="W2 --- GI3" sourcePoint="W2" destinationPoint="GI3" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="-40" y="-480"/>
      <controlPoint x="-40" y="-400"/>
    </pathLayout>
  </path>
  <path name="GI3 --- W3" sourcePoint="GI3" destinationPoint="W3" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="-40" y="-400"/>
      <controlPoint x="-40" y="-320"/>
    </pathLayout>
  </path>
  <path name="E2 --- GO3" sourcePoint="E2" destinationPoint="GO3" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1480" y="-320"/>
      <controlPoint x="1480" y="-400"/>
    </pathLayout>
  </path>
  <path name="GO3 --- E3" sourcePoint="GO3" destinationPoint="E3" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1480" y="-400"/>
      <controlPoint x="1480" y="-480"/>
    </pathLayout>
  </path>
  <path name="W3 --- GI4" sourcePoint="W3" destinationPoint="GI4" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="-40" y="-320"/>
      <controlPoint x="-40" y="-240"/>
    </pathLayout>
  </path>
  <path name="GI4 --- W4" sourcePoint="GI4" destinationPoint="W4" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="-40" y="-240"/>
      <controlPoint x="-40" y="-160"/>
    </pathLayout>
  </path>
  <path name="E3 --- GO4" sourcePoint="E3" destinationPoint="GO4" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1480" y="-480"/>
      <controlPoint x="1480" y="-560"/>
    </pathLayout>
  </path>
  <path name="GO4 --- E4" sourcePoint="GO4" destinationPoint="E4" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1480" y="-560"/>
      <controlPoint x="1480" y="-640"/>
    </pathLayout>
  </path>
  <path name="W4 --- GI5" sourcePoint="W4" destinationPoint="GI5" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="-40" y="-160"/>
      <controlPoint x="-40" y="-80"/>
    </pathLayout>
  </path>
  <path name="GI5 --- B0" sourcePoint="GI5" destinationPoint="B0" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="-40" y="-80"/>
      <controlPoint x="-40" y="0"/>
    </pathLayout>
  </path>
  <path name="E4 --- GO5" sourcePoint="E4" destinationPoint="GO5" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1480" y="-640"/>
      <controlPoint x="1480" y="-720"/>
    </pathLayout>
  </path>
  <path name="GO5 --- T0" sourcePoint="GO5" destinationPoint="T0" length="5981" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1480" y="-720"/>
      <controlPoint x="1480" y="-800"/>
    </pathLayout>
  </path>
  <path name="T0 --- PK1" sourcePoint="T0" destinationPoint="PK1" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1440" y="-840"/>
      <controlPoint x="1380" y="-840"/>
    </pathLayout>
  </path>
  <path name="PK1 --- T1" sourcePoint="PK1" destinationPoint="T1" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1380" y="-840"/>
      <controlPoint x="1320" y="-840"/>
    </pathLayout>
  </path>
  <path name="T1 --- PK2" sourcePoint="T1" destinationPoint="PK2" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1320" y="-840"/>
      <controlPoint x="1260" y="-840"/>
    </pathLayout>
  </path>
  <path name="PK2 --- T2" sourcePoint="PK2" destinationPoint="T2" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1260" y="-840"/>
      <controlPoint x="1200" y="-840"/>
    </pathLayout>
  </path>
  <path name="T2 --- PK3" sourcePoint="T2" destinationPoint="PK3" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1200" y="-840"/>
      <controlPoint x="1140" y="-840"/>
    </pathLayout>
  </path>
  <path name="PK3 --- T3" sourcePoint="PK3" destinationPoint="T3" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="1140" y="-840"/>
      <controlPoint x="1080" y="-840"/>
    </pathLayout>
  </path>
  <path name="T5 --- PK4" sourcePoint="T5" destinationPoint="PK4" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="840" y="-840"/>
      <controlPoint x="780" y="-840"/>
    </pathLayout>
  </path>
  <path name="PK4 --- T6" sourcePoint="PK4" destinationPoint="T6" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="780" y="-840"/>
      <controlPoint x="720" y="-840"/>
    </pathLayout>
  </path>
  <path name="T6 --- PK5" sourcePoint="T6" destinationPoint="PK5" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="720" y="-840"/>
      <controlPoint x="660" y="-840"/>
    </pathLayout>
  </path>
  <path name="PK5 --- T7" sourcePoint="PK5" destinationPoint="T7" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="660" y="-840"/>
      <controlPoint x="600" y="-840"/>
    </pathLayout>
  </path>
  <path name="T9 --- PK6" sourcePoint="T9" destinationPoint="PK6" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="360" y="-840"/>
      <controlPoint x="300" y="-840"/>
    </pathLayout>
  </path>
  <path name="PK6 --- T10" sourcePoint="PK6" destinationPoint="T10" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="300" y="-840"/>
      <controlPoint x="240" y="-840"/>
    </pathLayout>
  </path>
  <path name="T10 --- PK7" sourcePoint="T10" destinationPoint="PK7" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="240" y="-840"/>
      <controlPoint x="180" y="-840"/>
    </pathLayout>
  </path>
  <path name="PK7 --- T11" sourcePoint="PK7" destinationPoint="T11" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="180" y="-840"/>
      <controlPoint x="120" y="-840"/>
    </pathLayout>
  </path>
  <path name="T11 --- PK8" sourcePoint="T11" destinationPoint="PK8" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="120" y="-840"/>
      <controlPoint x="60" y="-840"/>
    </pathLayout>
  </path>
  <path name="PK8 --- T12" sourcePoint="PK8" destinationPoint="T12" length="5249" maxVelocity="500" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="BEZIER" layerId="0">
      <controlPoint x="60" y="-840"/>
      <controlPoint x="0" y="-840"/>
    </pathLayout>
  </path>
  <path name="B2 --- CH1" sourcePoint="B2" destinationPoint="CH1" length="6000" maxVelocity="400" maxReverseVelocity="400" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B6 --- CH2" sourcePoint="B6" destinationPoint="CH2" length="6000" maxVelocity="400" maxReverseVelocity="400" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="B10 --- CH3" sourcePoint="B10" destinationPoint="CH3" length="6000" maxVelocity="400" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <path name="CH3 --- B10" sourcePoint="CH3" destinationPoint="B10" length="6000" maxVelocity="400" maxReverseVelocity="0" locked="false">
    <pathLayout connectionType="DIRECT" layerId="0"/>
  </path>
  <vehicle name="Vehicle-01" energyLevelCritical="15" energyLevelGood="60" energyLevelFullyRecharged="95" energyLevelSufficientlyRecharged="50" maxVelocity="1000" maxReverseVelocity="400">
    <boundingBox length="1000" width="800" height="500" referenceOffsetX="0" referenceOffsetY="0"/>
    <vehicleLayout color="#FF9900"/>
  </vehicle>
  <vehicle name="Vehicle-02" energyLevelCritical="15" energyLevelGood="60" energyLevelFullyRecharged="95" energyLevelSufficientlyRecharged="50" maxVelocity="1000" maxReverseVelocity="400">
    <boundingBox length="1000" width="800" height="500" referenceOffsetX="0" referenceOffsetY="0"/>
    <vehicleLayout color="#FF9900"/>
  </vehicle>
  <vehicle name="Vehicle-03" energyLevelCritical="15" energyLevelGood="60" energyLevelFullyRecharged="95" energyLevelSufficientlyRecharged="50" maxVelocity="1000" maxReverseVelocity="400">
    <boundingBox length="1000" width="800" height="500" referenceOffsetX="0" referenceOffsetY="0"/>
    <vehicleLayout color="#FF9900"/>
  </vehicle>
  <vehicle name="Vehicle-04" energyLevelCritical="15" energyLevelGood="60" energyLevelFullyRecharged="95" energyLevelSufficientlyRecharged="50" maxVelocity="1000" maxReverseVelocity="400">
    <boundingBox length="1000" width="800" height="500" referenceOffsetX="0" referenceOffsetY="0"/>
    <vehicleLayout color="#FF9900"/>
  </vehicle>
  <vehicle name="Vehicle-05" energyLevelCritical="15" energyLevelGood="60" energyLevelFullyRecharged="95" energyLevelSufficientlyRecharged="50" maxVelocity="1000" maxReverseVelocity="400">
    <boundingBox length="1000" width="800" height="500" referenceOffsetX="0" referenceOffsetY="0"/>
    <vehicleLayout color="#FF9900"/>
  </vehicle>
  <vehicle name="Vehicle-06" energyLevelCritical="15" energyLevelGood="60" energyLevelFullyRecharged="95" energyLevelSufficientlyRecharged="50" maxVelocity="1000" maxReverseVelocity="400">
    <boundingBox length="1000" width="800" height="500" referenceOffsetX="0" referenceOffsetY="0"/>
    <vehicleLayout color="#FF9900"/>
  </vehicle>
  <vehicle name="Vehicle-07" energyLevelCritical="15" energyLevelGood="60" energyLevelFullyRecharged="95" energyLevelSufficientlyRecharged="50" maxVelocity="1000" maxReverseVelocity="400">
    <boundingBox length="1000" width="800" height="500" referenceOffsetX="0" referenceOffsetY="0"/>
    <vehicleLayout color="#FF9900"/>
  </vehicle>
  <vehicle name="Vehicle-08" energyLevelCritical="15" energyLevelGood="60" energyLevelFullyRecharged="95" energyLevelSufficientlyRecharged="50" maxVelocity="1000" maxReverseVelocity="400">
    <boundingBox length="1000" width="800" height="500" referenceOffsetX="0" referenceOffsetY="0"/>
    <vehicleLayout color="#FF9900"/>
  </vehicle>
  <locationType name="Goods-in">
    <allowedOperation name="Load cargo"/>
    <locationTypeLayout locationRepresentation="LOAD_TRANSFER_GENERIC"/>
  </locationType>
  <locationType name="Goods-out">
    <allowedOperation name="Unload cargo"/>
    <locationTypeLayout locationRepresentation="LOAD_TRANSFER_GENERIC"/>
  </locationType>
  <locationType name="Rack">
    <allowedOperation name="Load cargo"/>
    <allowedOperation name="Unload cargo"/>
    <locationTypeLayout locationRepresentation="LOAD_TRANSFER_ALT_1"/>
  </locationType>
  <locationType name="Charger">
    <allowedOperation name="CHARGE"/>
    <locationTypeLayout locationRepresentation="RECHARGE_GENERIC"/>
  </locationType>
  <location name="Rack A1" positionX="28500" positionY="4000" positionZ="0" locked="false" type="Rack">
    <link point="RA1">
      <allowedOperation name="Unload cargo"/>
    </link>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Rack A2" positionX="19500" positionY="12000" positionZ="0" locked="false" type="Rack">
    <link point="RA2">
      <allowedOperation name="Load cargo"/>
    </link>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Rack A3" positionX="28500" positionY="20000" positionZ="0" locked="false" type="Rack">
    <link point="RA3">
      <allowedOperation name="Unload cargo"/>
    </link>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Rack A4" positionX="19500" positionY="28000" positionZ="0" locked="false" type="Rack">
    <link point="RA4">
      <allowedOperation name="Load cargo"/>
    </link>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Rack A5" positionX="28500" positionY="36000" positionZ="0" locked="false" type="Rack">
    <link point="RA5">
      <allowedOperation name="Unload cargo"/>
    </link>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Rack C1" positionX="52500" positionY="36000" positionZ="0" locked="false" type="Rack">
    <link point="RC1">
      <allowedOperation name="Unload cargo"/>
    </link>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Rack C2" positionX="43500" positionY="28000" positionZ="0" locked="false" type="Rack">
    <link point="RC2">
      <allowedOperation name="Load cargo"/>
    </link>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Rack C3" positionX="52500" positionY="20000" positionZ="0" locked="false" type="Rack">
    <link point="RC3">
      <allowedOperation name="Unload cargo"/>
    </link>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Rack C4" positionX="43500" positionY="12000" positionZ="0" locked="false" type="Rack">
    <link point="RC4">
      <allowedOperation name="Load cargo"/>
    </link>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Rack C5" positionX="52500" positionY="4000" positionZ="0" locked="false" type="Rack">
    <link point="RC5">
      <allowedOperation name="Unload cargo"/>
    </link>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Goods-in 1" positionX="-5500" positionY="36000" positionZ="0" locked="false" type="Goods-in">
    <link point="GI1"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Goods-out 1" positionX="77500" positionY="4000" positionZ="0" locked="false" type="Goods-out">
    <link point="GO1"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Goods-in 2" positionX="-5500" positionY="28000" positionZ="0" locked="false" type="Goods-in">
    <link point="GI2"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Goods-out 2" positionX="77500" positionY="12000" positionZ="0" locked="false" type="Goods-out">
    <link point="GO2"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Goods-in 3" positionX="-5500" positionY="20000" positionZ="0" locked="false" type="Goods-in">
    <link point="GI3"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Goods-out 3" positionX="77500" positionY="20000" positionZ="0" locked="false" type="Goods-out">
    <link point="GO3"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Goods-in 4" positionX="-5500" positionY="12000" positionZ="0" locked="false" type="Goods-in">
    <link point="GI4"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Goods-out 4" positionX="77500" positionY="28000" positionZ="0" locked="false" type="Goods-out">
    <link point="GO4"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Goods-in 5" positionX="-5500" positionY="4000" positionZ="0" locked="false" type="Goods-in">
    <link point="GI5"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Goods-out 5" positionX="77500" positionY="36000" positionZ="0" locked="false" type="Goods-out">
    <link point="GO5"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Charger 1" positionX="12000" positionY="-7000" positionZ="0" locked="false" type="Charger">
    <link point="CH1"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Charger 2" positionX="36000" positionY="-7000" positionZ="0" locked="false" type="Charger">
    <link point="CH2"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <location name="Charger 3" positionX="60000" positionY="-7000" positionZ="0" locked="false" type="Charger">
    <link point="CH3"/>
    <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" layerId="0"/>
  </location>
  <block name="Block charger 1" type="SINGLE_VEHICLE_ONLY">
    <member name="CH1"/>
    <member name="B2 --- CH1"/>
    <member name="Charger 1"/>
    <blockLayout color="#33CC00"/>
  </block>
  <block name="Block charger 2" type="SINGLE_VEHICLE_ONLY">
    <member name="CH2"/>
    <member name="B6 --- CH2"/>
    <member name="Charger 2"/>
    <blockLayout color="#33CC00"/>
  </block>
  <block name="Block charger 3" type="SINGLE_VEHICLE_ONLY">
    <member name="CH3"/>
    <member name="B10 --- CH3"/>
    <member name="CH3 --- B10"/>
    <member name="Charger 3"/>
    <blockLayout color="#33CC00"/>
  </block>
  <visualLayout name="VLayout" scaleX="50.0" scaleY="50.0">
    <layer id="0" ordinal="0" visible="true" name="Default layer" groupId="0"/>
    <layerGroup id="0" name="Default layer group" visible="true"/>
  </visualLayout>
</model>
