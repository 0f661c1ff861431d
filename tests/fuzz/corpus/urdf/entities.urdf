base_link tool0
<?xml version="1.0"?><robot name="x"><link name="&#0;&amp;&#xFFFF;"/></robot>