<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <route id="through" edges="main"/>
    <flow id="speedy.main" type="speedy" route="through" begin="0" end="900" vehsPerHour="816" departLane="random" departSpeed="desired"/>
    <flow id="cautious.main" type="cautious" route="through" begin="0" end="900" vehsPerHour="792" departLane="random" departSpeed="desired"/>
    <flow id="keep-right.main" type="keep-right" route="through" begin="0" end="900" vehsPerHour="792" departLane="random" departSpeed="desired"/>
</routes>
