<?xml version="1.0" encoding="utf-8"?>
<annotations>
  <version>1.1</version>
  <meta>
    <task>
      <size>2</size>
      <mode>annotation</mode>
      <labels>
        <label>
          <name>r_brow_outer</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>r_brow_centre</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>r_brow_inner</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>l_brow_inner</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>l_brow_centre</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>l_brow_outer</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>r_eye_outer</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>r_eye_centre</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>r_eye_inner</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>l_eye_inner</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>l_eye_centre</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>l_eye_outer</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>r_nostril</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>nose_tip</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>l_nostril</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>r_mouth_corner</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>mouth_centre</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>l_mouth_corner</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>chin</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_01</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_02</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_03</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_04</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_05</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_06</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_07</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_08</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_10</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_11</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_12</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_13</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_14</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_15</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_16</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>contour_17</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>nose_ridge_top</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>nose_ridge_upper</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
        <label>
          <name>nose_ridge_lower</name>
          <type>points</type>
          <attributes>
          </attributes>
        </label>
      </labels>
    </task>
  A/meta>
  <image id="0" name="000000.png" width="128" height="128">
    <points label="r_brow_outer" source="manual" occluded="0" points="43.433,36.778" z_order="0">
    </points>
    <points label="r_brow_centre" source="manual" occluded="0" points="62.238,36.109" z_order="0">
    </points>
    <points label="r_brow_inner" source="manual" occluded="0" points="75.257,34.128" z_order="0">
    </points>
    <points label="l_brow_inner" source="manual" occluded="0" points="86.257,30.143" z_order="0">
    </points>
    <points label="l_brow_centre" source="manual" occluded="0" points="93.659,24.726" z_order="0">
    </points>
    <points label="l_brow_outer" source="manual" occluded="1" points="93.672,18.577" z_order="0">
    </points>
    <points label="r_eye_outer" source="manual" occluded="0" points="56.570,46.349" z_order="0">
    </points>
    <points label="r_eye_centre" source="manual" occluded="0" points="63.397,45.530" z_order="0">
    </points>
    <points label="r_eye_inner" source="manual" occluded="0" points="68.708,43.889" z_order="0">
    </points>
    <points label="l_eye_inner" source="manual" occluded="0" points="83.340,38.588" z_order="0">
    </points>
    <points label="l_eye_centre" source="manual" occluded="0" points="88.595,36.402" z_order="0">
    </points>
    <points label="l_eye_outer" source="manual" occluded="1" points="91.611,33.654" z_order="0">
    </points>
    <points label="r_nostril" source="manual" occluded="0" points="78.819,64.602" z_order="0">
    </points>
    <points label="nose_tip" source="manual" occluded="0" points="89.095,61.253" z_order="0">
    </points>
    <points label="l_nostril" source="manual" occluded="1" points="87.044,61.622" z_order="0">
    </points>
    <points label="r_mouth_corner" source="manual" occluded="1" points="69.182,78.108" z_order="0">
    </points>
    <points label="mouth_centre" source="manual" occluded="0" points="82.228,75.777" z_order="0">
    </points>
    <points label="l_mouth_corner" source="manual" occluded="0" points="88.540,71.095" z_order="0">
    </points>
    <points label="chin" source="manual" occluded="0" points="79.607,98.374" z_order="0">
    </points>
    <points label="contour_01" source="manual" occluded="0" points="30.394,37.826" z_order="0">
    </points>
    <points label="contour_02" source="manual" occluded="0" points="25.770,51.989" z_order="0">
    </points>
    <points label="contour_03" source="manual" occluded="0" points="26.541,59.922" z_order="0">
    </points>
    <points label="contour_04" source="manual" occluded="0" points="32.635,77.352" z_order="0">
    </points>
    <points label="contour_05" source="manual" occluded="0" points="39.597,84.640" z_order="0">
    </points>
    <points label="contour_06" source="manual" occluded="0" points="47.544,89.907" z_order="0">
    </points>
    <points label="contour_07" source="manual" occluded="0" points="62.008,96.697" z_order="0">
    </points>
    <points label="contour_08" source="manual" occluded="0" points="73.934,99.462" z_order="0">
    </points>
    <points label="contour_10" source="manual" occluded="0" points="84.124,95.771" z_order="0">
   l="contour_02" source="manual" occluded="0" points="32.086,72.534" z_order="0">
    </points>
    <points label="contour_03" source="manual" occluded="0" points="35.369,79.772" z_order="0">
    </points>
    <points label="contour_04" source="manual" occluded="0" points="45.645,94.813" z_order="0">
    </points>
    <points label="contour_05" source="manual" occluded="0" points="52.535,100.156" z_order="0">
    </points>
    <points label="contour_06" source="manual" occluded="0" points="59.245,103.394" z_order="0">
    </points>
    <points label="contour_07" source="manual" occluded="0" points="71.780,106.909" z_order="0">
    </points>
    <points label="contour_08" source="manual" occluded="0" points="82.639,107.432" z_order="0">
    </points>
    <points label="contour_10" source="manual" occluded="0" points="93.638,102.906" z_order="0">
    </points>
    <points label="contour_11" source="manual" occluded="0" points="99.092,95.671" z_order="0">
    </points>
    <points label="contour_12" source="manual" occluded="0" points="102.503,85.593" z_order="0">
    </points>
    <points label="contour_13" source="manual" occluded="0" points="103.069,79.362" z_order="0">
    </points>
    <points label="contour_14" source="manual" occluded="1" points="102.807,71.292" z_order="0">
    </points>
    <points label="contour_15" source="manual" occluded="0" points="100.223,54.074" z_order="0">
    </points>
    <points label="contour_16" source="manual" occluded="0" points="98.313,47.031" z_order="0">
    </points>
    <points label="contour_17" source="manual" occluded="1" points="92.974,31.693" z_order="0">
    </points>
    <points label="nose_ridge_top" source="manual" occluded="0" points="69.312,51.329" z_order="0">
    </points>
    <points label="nose_ridge_upper" source="manual" occluded="0" points="73.022,58.486" z_order="0">
    </points>
    <points label="nose_ridge_lower" source="manual" occluded="0" points="76.267,64.796" z_order="0">
    </points>
  </image>
</annotations>
