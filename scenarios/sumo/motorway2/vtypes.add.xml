<?xml version="1.0" encoding="UTF-8"?>
<!-- drive_irl driver styles (see scenarios/sumo/build.py). -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <vType id="speedy" vClass="passenger" color="1,0,0" carFollowModel="Krauss" speedFactor="1.25" speedDev="0.05"
           tau="0.6" minGap="1.5" accel="3.5" decel="5.5" sigma="0.2"
           lcSpeedGain="3.0" lcKeepRight="0.2" lcAssertive="2.0" lcCooperative="0.3"/>
    <vType id="cautious" vClass="passenger" color="0,0,1" carFollowModel="IDM" speedFactor="0.85" speedDev="0.05"
           tau="2.2" minGap="4.0" accel="1.4" decel="3.0" sigma="0.3"
           lcSpeedGain="0.3" lcKeepRight="1.0" lcAssertive="0.7" lcCooperative="1.0"/>
    <vType id="keep-right" vClass="passenger" color="0,1,0" carFollowModel="Krauss" speedFactor="1.0" speedDev="0.05"
           tau="1.2" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5"
           lcSpeedGain="0.1" lcKeepRight="30.0" lcAssertive="1.0" lcCooperative="1.0"/>
</additional>
