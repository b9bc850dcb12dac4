<!-- expect: broken-scenarios/unknown_element.xml:3: <comand>: unexpected element inside <scenario>; expected <description>, <command>, <param>, <stall> or <delay> -->
<scenario name="x" duration_s="10">
  <comand t_s="0.5" mode="stop"/>
</scenario>
