//! Reads the ScalarVariables of `modelDescription.xml` (name, causality, start, unit,
//! description) for the variable tables of `documentation/index.html`.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// One `<ScalarVariable>` with the attributes of its type element.
#[derive(Debug, Clone, Default)]
pub struct Variable {
    pub name: String,
    pub value_reference: String,
    pub causality: String,
    pub variability: String,
    pub description: String,
    /// `Real`, `Integer`, `Boolean` or `String`.
    pub type_name: String,
    pub start: String,
    pub unit: String,
    pub display_unit: String,
}

fn attribute(e: &BytesStart, key: &str) -> Result<Option<String>, String> {
    for a in e.attributes() {
        let a = a.map_err(|err| format!("bad XML attribute: {err}"))?;
        if a.key.as_ref() == key.as_bytes() {
            let v = a
                .unescape_value()
                .map_err(|err| format!("bad XML attribute value for {key}: {err}"))?;
            return Ok(Some(v.into_owned()));
        }
    }
    Ok(None)
}

/// The attributes of the root `<fmiModelDescription>` element (modelName, guid, ...), in order.
pub fn model_attributes(xml: &str) -> Result<Vec<(String, String)>, String> {
    let mut reader = Reader::from_str(xml);
    loop {
        match reader
            .read_event()
            .map_err(|e| format!("XML error at byte {}: {e}", reader.buffer_position()))?
        {
            Event::Start(ref e) | Event::Empty(ref e)
                if e.name().as_ref() == b"fmiModelDescription" =>
            {
                let mut out = Vec::new();
                for a in e.attributes() {
                    let a = a.map_err(|err| format!("bad XML attribute: {err}"))?;
                    let v = a
                        .unescape_value()
                        .map_err(|err| format!("bad XML value: {err}"))?;
                    out.push((
                        String::from_utf8_lossy(a.key.as_ref()).into_owned(),
                        v.into_owned(),
                    ));
                }
                return Ok(out);
            }
            Event::Eof => return Err("no <fmiModelDescription> element".into()),
            _ => {}
        }
    }
}

/// Parses every ScalarVariable of the model description, in document order.
pub fn parse(xml: &str) -> Result<Vec<Variable>, String> {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().trim_text(true);
    let mut out = Vec::new();
    let mut current: Option<Variable> = None;
    // SimpleType name -> (unit, displayUnit), for variables that only give a declaredType
    let mut types: Vec<(String, String, String)> = Vec::new();
    let mut simple_type: Option<String> = None;
    loop {
        let event = reader
            .read_event()
            .map_err(|e| format!("XML error at byte {}: {e}", reader.buffer_position()))?;
        match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let is_empty = matches!(event, Event::Empty(_));
                let tag = e.name();
                match tag.as_ref() {
                    b"ScalarVariable" => {
                        let get = |k: &str| -> Result<String, String> {
                            Ok(attribute(e, k)?.unwrap_or_default())
                        };
                        let v = Variable {
                            name: get("name")?,
                            value_reference: get("valueReference")?,
                            causality: attribute(e, "causality")?.unwrap_or_else(|| "local".into()),
                            variability: attribute(e, "variability")?
                                .unwrap_or_else(|| "continuous".into()),
                            description: get("description")?,
                            ..Variable::default()
                        };
                        if is_empty {
                            out.push(v);
                        } else {
                            current = Some(v);
                        }
                    }
                    b"SimpleType" => simple_type = attribute(e, "name")?,
                    b"Real" if current.is_none() && simple_type.is_some() => {
                        types.push((
                            simple_type.clone().unwrap_or_default(),
                            attribute(e, "unit")?.unwrap_or_default(),
                            attribute(e, "displayUnit")?.unwrap_or_default(),
                        ));
                    }
                    b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration" => {
                        if let Some(v) = current.as_mut() {
                            v.type_name = String::from_utf8_lossy(tag.as_ref()).into_owned();
                            v.start = attribute(e, "start")?.unwrap_or_default();
                            v.unit = attribute(e, "unit")?.unwrap_or_default();
                            v.display_unit = attribute(e, "displayUnit")?.unwrap_or_default();
                            if let Some(declared) = attribute(e, "declaredType")? {
                                if let Some((_, u, d)) = types.iter().find(|t| t.0 == declared) {
                                    if v.unit.is_empty() {
                                        v.unit = u.clone();
                                    }
                                    if v.display_unit.is_empty() {
                                        v.display_unit = d.clone();
                                    }
                                }
                            }
                        }
                    }
                    _ => {}
                }
            }
            Event::End(ref e) if e.name().as_ref() == b"SimpleType" => simple_type = None,
            Event::End(ref e) if e.name().as_ref() == b"ScalarVariable" => {
                if let Some(v) = current.take() {
                    out.push(v);
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if out.is_empty() {
        return Err("modelDescription.xml has no ScalarVariable".into());
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_name_start_unit_description() {
        let xml = r#"<fmiModelDescription><TypeDefinitions>
          <SimpleType name="Pressure"><Real quantity="Pressure" unit="Pa" displayUnit="bar"/></SimpleType>
          </TypeDefinitions><ModelVariables>
          <ScalarVariable name="yo" valueReference="7" causality="parameter" variability="tunable"
             description="pilot spring precompression &lt;set pressure&gt;">
            <Real start="0.002" unit="m" displayUnit="mm"/>
          </ScalarVariable>
          <ScalarVariable name="P" valueReference="0" causality="output"><Real declaredType="Pressure"/></ScalarVariable>
        </ModelVariables></fmiModelDescription>"#;
        let v = parse(xml).unwrap();
        assert_eq!(v.len(), 2);
        assert_eq!(v[0].name, "yo");
        assert_eq!(v[0].start, "0.002");
        assert_eq!(v[0].unit, "m");
        assert_eq!(v[0].display_unit, "mm");
        assert_eq!(v[0].variability, "tunable");
        assert_eq!(
            v[0].description,
            "pilot spring precompression <set pressure>"
        );
        assert_eq!(v[1].causality, "output");
        assert_eq!(v[1].variability, "continuous");
        assert_eq!(v[1].type_name, "Real");
        assert_eq!(
            (v[1].unit.as_str(), v[1].display_unit.as_str()),
            ("Pa", "bar")
        );
    }

    #[test]
    fn root_attributes() {
        let a = model_attributes(
            r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="2.0" guid="{x}"/>"#,
        )
        .unwrap();
        assert_eq!(
            a,
            vec![
                ("fmiVersion".into(), "2.0".into()),
                ("guid".into(), "{x}".into())
            ]
        );
    }

    #[test]
    fn empty_model_is_an_error() {
        assert!(parse("<fmiModelDescription/>").is_err());
    }
}
