<nodes>
    <node id="W" x="0" y="0"/>
    <node id="E" x="2000" y="0"/>
</nodes>
