<!-- expect: broken-scenarios/duration_missing.xml:2: <scenario>: missing attribute 'duration_s' (e.g. duration_s="420") -->
<scenario name="x">
  <command t_s="0.5" mode="stop"/>
</scenario>
