<additional>
    <containerStop id="pickE" lane="BE_0" startPos="14" endPos="19" lines="pick"/>
    <containerStop id="dropD" lane="CD_0" startPos="24" endPos="29">
        <param key="agv.type" value="drop"/>
    </containerStop>
    <parkingArea id="parkA" lane="DA_0" startPos="14" endPos="19" roadsideCapacity="1"/>
    <chargingStation id="chargeF" lane="DF_0" startPos="9" endPos="14" power="3000"/>
</additional>
