<edges>
    <edge id="WE" from="W" to="E" numLanes="3" speed="19.44"/>
    <edge id="EW" from="E" to="W" numLanes="3" speed="19.44"/>
</edges>
