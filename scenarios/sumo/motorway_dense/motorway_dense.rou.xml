<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <route id="through" edges="main_in merge main_out"/>
    <route id="onramp" edges="ramp merge main_out"/>
    <flow id="speedy.main" type="speedy" route="through" begin="0" end="900" vehsPerHour="1306" departLane="random" departSpeed="desired"/>
    <flow id="speedy.ramp" type="speedy" route="onramp" begin="0" end="900" vehsPerHour="218" departLane="0" departSpeed="desired"/>
    <flow id="cautious.main" type="cautious" route="through" begin="0" end="900" vehsPerHour="1267" departLane="random" departSpeed="desired"/>
    <flow id="cautious.ramp" type="cautious" route="onramp" begin="0" end="900" vehsPerHour="211" departLane="0" departSpeed="desired"/>
    <flow id="keep-right.main" type="keep-right" route="through" begin="0" end="900" vehsPerHour="1267" departLane="random" departSpeed="desired"/>
    <flow id="keep-right.ramp" type="keep-right" route="onramp" begin="0" end="900" vehsPerHour="211" departLane="0" departSpeed="desired"/>
</routes>
